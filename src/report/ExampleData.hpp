#pragma once
// The shipped example data (analysis/data/example-comparison.csv), compiled into the binary at build time
// so that an installed `helicoseir reproduce` has it on any machine, with no path into the source tree.
#include <string_view>

namespace helicoseir::report {

// The name the data is shown under in reports and messages.
inline constexpr std::string_view kExampleComparisonName = "example-comparison.csv";

// The file's text, byte for byte.
std::string_view example_comparison_data();

}  // namespace helicoseir::report
