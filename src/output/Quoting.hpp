#pragma once
// Text put into the commands that render figures. User paths never enter a gnuplot script: gnuplot runs in
// the output folder, given to the shell by shell_quoted(), and the scripts name their files relative to it.
#include <string>

namespace helicoseir::output {

// `text` as one POSIX shell word: in single quotes, each quote as '\''. Any byte but NUL is safe inside
// single quotes (newlines, $, backquotes and backslashes included).
std::string shell_quoted(const std::string& text);

// `text` as a gnuplot single-quoted string: a quote doubled. A line break ends a gnuplot command even inside
// quotes, so text with one cannot be quoted: InputError naming it.
std::string gnuplot_quoted(const std::string& text);

}  // namespace helicoseir::output
