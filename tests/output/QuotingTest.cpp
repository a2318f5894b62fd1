#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>

#include "common/Errors.hpp"
#include "output/Quoting.hpp"

namespace helicoseir::output {
namespace {

// What /bin/sh makes of `printf %s WORD`: the quoted word must come back byte for byte, and run nothing.
std::string through_the_shell(const std::string& word) {
  FILE* sh = ::popen(("printf %s " + shell_quoted(word)).c_str(), "r");
  std::string out;
  std::array<char, 256> buffer{};
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), sh)) > 0;) out.append(buffer.data(), n);
  ::pclose(sh);
  return out;
}

const char* const kHostile[] = {"plain",           "q'; touch x; '", "''",        "dq\"x\"",      "line\nbreak",
                                "back\\slash\\",   "$(echo run)",    "`echo run`", "$HOME ${x}", "ch\xc3\xa2\xc3\xaene",
                                "-n", "a b\tc",    "*", "!"};

TEST(Quoting, ShellWordComesBackUnchanged) {
  for (const std::string text : kHostile) EXPECT_EQ(through_the_shell(text), text) << text;
}

TEST(Quoting, ShellQuoteOfAQuote) { EXPECT_EQ(shell_quoted("a'b"), "'a'\\''b'"); }

TEST(Quoting, GnuplotDoublesQuotes) {
  EXPECT_EQ(gnuplot_quoted("diagram.gp"), "'diagram.gp'");
  EXPECT_EQ(gnuplot_quoted("it's"), "'it''s'");
  EXPECT_EQ(gnuplot_quoted("a\\b\"c`d`$e"), "'a\\b\"c`d`$e'");  // no escapes or substitution in '...'
}

TEST(Quoting, GnuplotRefusesLineBreaks) {
  // A line break ends the command even inside quotes: the rest would run as gnuplot commands.
  EXPECT_THROW(gnuplot_quoted("a\nsystem 'touch x'"), InputError);
  EXPECT_THROW(gnuplot_quoted("a\rb"), InputError);
}

}  // namespace
}  // namespace helicoseir::output
