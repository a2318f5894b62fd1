#include "lumped/ModelKind.hpp"

#include <array>
#include <string>
#include <utility>

#include "common/Errors.hpp"

namespace helicoseir::lumped {

namespace {
constexpr std::array<std::pair<ModelKind, const char*>, 2> kNames{{{ModelKind::Ancf, "ancf"},
                                                                   {ModelKind::Lumped, "lumped"}}};
}  // namespace

ModelKind parse_model_kind(std::string_view text) {
  for (const auto& [kind, name] : kNames) {
    if (text == name) return kind;
  }
  throw InputError("'" + std::string(text) + "' is not a model; valid: ancf (the ANCF cable) or lumped " +
                   "(the bead-spring chain)");
}

const char* model_kind_name(ModelKind kind) {
  for (const auto& [k, name] : kNames) {
    if (k == kind) return name;
  }
  return "unknown";
}

}  // namespace helicoseir::lumped
