#pragma once
// The text tables the commands print without --json (one layout for every command).
#include <string>
#include <vector>

namespace helicoseir::report {

enum class Values { Left, Right };

// Columns padded to their widest cell, two spaces apart; the first column left-aligned, the others as
// `values` says (numbers right-aligned, so that their digits line up).
std::string aligned(const std::vector<std::vector<std::string>>& rows, Values values);

}  // namespace helicoseir::report
