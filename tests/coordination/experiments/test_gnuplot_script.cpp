#include "coordination/experiments/gnuplot_script.hpp"

#include <gtest/gtest.h>

namespace icosa::coordination::experiments {
namespace {

TEST(GnuplotScript, WritesLinesInOrderAndQuotesText) {
  GnuplotScript gp;
  gp.comment("two\nlines")
      .png_terminal(900, 600)
      .output("a'b.png")
      .set("grid")
      .set_text("title", "`rm -rf` it's")
      .unset("key");
  EXPECT_EQ(gp.text(),
            "# two\n# lines\nset terminal pngcairo size 900,600\nset output 'a''b.png'\n"
            "set grid\nset title '`rm -rf` it''s'\nunset key\n");
}

TEST(GnuplotScript, TerminalOptions) {
  GnuplotScript gp;
  gp.png_terminal(1000, 650, "Sans,11", false);
  EXPECT_EQ(gp.text(), "set terminal pngcairo noenhanced size 1000,650 font 'Sans,11'\n");
}

TEST(GnuplotScript, PlotJoinsSeriesAndAppendsInlineRows) {
  GnuplotScript gp;
  gp.plot(
      {PlotSeries::file("d.csv", "using 1:2 with lines").titled("one"),
       PlotSeries::same_file("using 1:3 with lines"),
       PlotSeries::rows({"1,2", "3,4"}, "using 1:2 with points").titled("marks"),
       PlotSeries::expression("INTACT", "with lines").titled_by("'x'.n").for_each("[n in \"1\"]")});
  EXPECT_EQ(gp.text(),
            "plot 'd.csv' using 1:2 with lines title 'one', \\\n"
            "     '' using 1:3 with lines notitle, \\\n"
            "     '-' using 1:2 with points title 'marks', \\\n"
            "     for [n in \"1\"] INTACT with lines title 'x'.n\n"
            "1,2\n3,4\ne\n");
}

TEST(GnuplotString, DoublesQuotesAndFlattensLineBreaks) {
  EXPECT_EQ(gnuplot_string("a'b\nc"), "'a''b c'");
}

}  // namespace
}  // namespace icosa::coordination::experiments
