#pragma once
// The JSON and CSV forms moved to report/Json.hpp; the commands that still name them unqualified in
// helicoseir::cli find them here until they include report/Json.hpp themselves.
#include "report/Json.hpp"

namespace helicoseir::cli {

using report::dump;
using report::to_json;
using report::to_si_json;
using report::write_shape_csv;

}  // namespace helicoseir::cli
