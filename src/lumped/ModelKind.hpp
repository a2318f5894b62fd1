#pragma once
// The discretizations of the chain a user can choose (e.g. `--model ancf|lumped`): the ANCF cable
// (ancf::CableModel, the default and the paper's) and the bead-spring chain of this stage
// (LumpedChainModel), an independent cross-check. Declared here, the lowest stage that has both to offer
// (ancf depends on this stage), so that the analyses, the reports and the command line share one name.
#include <string_view>

namespace helicoseir::lumped {

enum class ModelKind { Ancf, Lumped };

// "ancf" or "lumped"; anything else is an InputError naming the value and the choices (the caller puts the
// option's name in front).
ModelKind parse_model_kind(std::string_view text);
// The name parse_model_kind reads.
const char* model_kind_name(ModelKind kind);

}  // namespace helicoseir::lumped
