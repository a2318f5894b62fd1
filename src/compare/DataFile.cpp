#include "compare/DataFile.hpp"

#include <array>
#include <fstream>
#include <sstream>

#include "common/Errors.hpp"
#include "common/Limits.hpp"
#include "common/DecimalText.hpp"

namespace helicoseir::compare {

namespace {

constexpr std::array<std::pair<Quantity, std::string_view>, 7> kQuantities{{
    {Quantity::TauFree, "tau_free"},
    {Quantity::YFree, "y_free"},
    {Quantity::XFree, "x_free"},
    {Quantity::TTop, "t_top"},
    {Quantity::PhiTopDeg, "phi_top_deg"},
    {Quantity::TopTension, "top_tension"},
    {Quantity::AlphaCritical, "alpha_critical"},
}};

constexpr std::string_view kHeader = "source,mode,alpha,quantity,value";
constexpr std::string_view kHeaderWithUncertainty = "source,mode,alpha,quantity,value,uncertainty";

// Shortens a field for an error message (fields come from arbitrary files).
std::string shown(std::string_view field) {
  std::string s(field.substr(0, 40));
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  }
  return "'" + s + (field.size() > 40 ? "...'" : "'");
}

class LineParser {
 public:
  LineParser(const std::string& name, int line) : name_(name), line_(line) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(name_ + " line " + std::to_string(line_) + ": " + what);
  }

  // RFC 4180 fields: quoted fields may hold commas and doubled quotes; unquoted ones hold no quote.
  std::vector<std::string> split(std::string_view text) const {
    std::vector<std::string> fields(1);
    std::size_t i = 0;
    while (i <= text.size()) {
      std::string& field = fields.back();
      if (i < text.size() && text[i] == '"') {
        ++i;
        for (;;) {
          if (i >= text.size()) fail("a quoted field is not closed");
          if (text[i] == '"') {
            if (i + 1 < text.size() && text[i + 1] == '"') {
              field += '"';
              i += 2;
              continue;
            }
            ++i;
            break;
          }
          field += text[i++];
        }
        if (i < text.size() && text[i] != ',') fail("a quoted field must be followed by ',' or the end of the line");
      } else {
        while (i < text.size() && text[i] != ',') {
          if (text[i] == '"') fail("a quote inside an unquoted field (quote the whole field)");
          field += text[i++];
        }
      }
      if (i >= text.size()) break;
      ++i;  // the comma
      fields.emplace_back();
    }
    return fields;
  }

  // A number by the rule of the command line (common/DecimalText.hpp).
  double number(const std::string& field, const char* column) const {
    double v = 0.0;
    switch (parse_decimal(field, v)) {
      case ParsedNumber::Ok: break;
      case ParsedNumber::NotANumber: fail(std::string(column) + " " + shown(field) + " is not a finite decimal number");
      case ParsedNumber::OutOfRange:
        fail(std::string(column) + " " + shown(field) +
             " is out of range for a double (magnitudes 2.2e-308 to 1.8e308, or 0)");
    }
    return v;
  }

  int mode(const std::string& field) const {
    int v = 0;
    if (parse_decimal(field, v) != ParsedNumber::Ok || v < 1 || v > kMaxMode) {
      fail("mode " + shown(field) + " must be an integer from 1 to " + std::to_string(kMaxMode));
    }
    return v;
  }

  Quantity quantity(const std::string& field) const {
    for (const auto& [q, name] : kQuantities) {
      if (field == name) return q;
    }
    fail("quantity " + shown(field) +
         " is not one of tau_free, y_free, x_free, t_top, phi_top_deg, top_tension, alpha_critical");
  }

  DataPoint point(const std::vector<std::string>& f) const {
    DataPoint p;
    p.line = line_;
    if (f[0].empty()) fail("source is empty: name where the value comes from");
    p.source = f[0];
    p.mode = mode(f[1]);
    p.quantity = quantity(f[3]);
    if (p.quantity == Quantity::AlphaCritical) {
      if (!f[2].empty()) fail("alpha must be empty for alpha_critical (got " + shown(f[2]) + ")");
    } else {
      const double a = number(f[2], "alpha");
      if (!(a > 0.0 && a <= kMaxAlpha)) {
        fail("alpha " + shown(f[2]) + " is out of range: need 0 < alpha <= 1e4");
      }
      p.alpha = a;
    }
    p.value = number(f[4], "value");
    if (f.size() > 5 && !f[5].empty()) {
      const double u = number(f[5], "uncertainty");
      if (!(u > 0.0)) fail("uncertainty " + shown(f[5]) + " must be > 0 (or empty)");
      p.uncertainty = u;
    }
    return p;
  }

 private:
  const std::string& name_;
  int line_;
};

}  // namespace

std::string quantity_name(Quantity q) {
  for (const auto& [quantity, name] : kQuantities) {
    if (quantity == q) return std::string(name);
  }
  return "";
}

std::vector<DataPoint> parse_data(std::string_view text, const std::string& name) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte-order mark
  std::vector<DataPoint> points;
  std::size_t columns = 0;
  int line = 0;
  while (!text.empty()) {
    ++line;
    const std::size_t eol = text.find('\n');
    std::string_view row = text.substr(0, eol);
    text.remove_prefix(eol == std::string_view::npos ? text.size() : eol + 1);
    if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
    if (row.find_first_not_of(" \t") == std::string_view::npos || row.front() == '#') continue;  // blank
    const LineParser parser(name, line);
    if (row.find('\0') != std::string_view::npos) parser.fail("the line contains a NUL byte");
    if (columns == 0) {
      if (row != kHeader && row != kHeaderWithUncertainty) {
        parser.fail("the header must be '" + std::string(kHeaderWithUncertainty) +
                    "' (uncertainty optional), got " + shown(row));
      }
      columns = row == kHeader ? 5 : 6;
      continue;
    }
    const std::vector<std::string> fields = parser.split(row);
    if (fields.size() != columns) {
      parser.fail(std::to_string(fields.size()) + " fields, the header has " + std::to_string(columns));
    }
    points.push_back(parser.point(fields));
  }
  if (columns == 0) throw InputError(name + ": no header line '" + std::string(kHeaderWithUncertainty) + "'");
  if (points.empty()) throw InputError(name + ": no data rows after the header");
  return points;
}

std::vector<DataPoint> read_data_file(const std::filesystem::path& path) {
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (!std::filesystem::is_regular_file(path, ec) || !in) throw InputError("cannot read the data file '" + path.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_data(text.str(), path.string());
}

}  // namespace helicoseir::compare
