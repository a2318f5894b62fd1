#pragma once
// The comparison with data as files: residuals.csv and the diagram with the data drawn over it
// (comparison.png/.svg, data in comparison_points.csv), and the one-line summary.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compare/Comparison.hpp"
#include "compare/DataFile.hpp"

namespace helicoseir::report {

// The data file read and checked against the model's domain (a mode must exist at its row's alpha, the
// modes and alpha within the diagram's range): InputError naming the file and the line. Cheap, so that
// callers can run it before any work.
std::vector<compare::DataPoint> read_checked_data(const std::string& path);
// The same for data held in memory (the example compiled into the binary); `name` stands for the file.
std::vector<compare::DataPoint> parse_checked_data(std::string_view text, const std::string& name);

// The data of `--data FILE`, or without it the shipped example compiled into the binary (so that the
// installed tool finds it from any folder), read and checked as above; `name` is the file's, or the example's.
struct ComparisonData {
  std::string name;
  std::vector<compare::DataPoint> points;
};
ComparisonData comparison_data(const std::optional<std::string>& path);

// residuals.csv and the comparison figure rendered into `dir`; returns the names of the files written
// (output::written_files: no PNG that was not drawn).
std::vector<std::string> write_comparison(const std::filesystem::path& dir, const compare::Comparison& c,
                                          bool log_alpha);

// "compare: N data rows from DATA; max |relative residual| ... ; wrote OUT/{...}" and a newline: `written` as
// write_comparison returned it.
std::string comparison_summary(const compare::Comparison& c, const std::string& data, const std::string& out,
                               const std::vector<std::string>& written);

}  // namespace helicoseir::report
