#pragma once
// Numbers leave the tool with 15 significant digits, in CSV and JSON alike, so that results are
// reproducible byte for byte and read back identically by pandas, gnuplot or a spreadsheet.
#include <string>

namespace helicoseir {

// The value rounded to 15 significant digits (what JSON output stores).
double round_significant(double value, int digits = 15);
// The value as text with 15 significant digits (what CSV output writes).
std::string format_number(double value, int digits = 15);

}  // namespace helicoseir
