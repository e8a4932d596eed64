#pragma once

// One way to write a gnuplot script, for every figure icosa draws (experiment curves, learning
// curves, trials, RIS maps, mission pictures). The script is built line by line, in the order
// gnuplot reads it; text that ends up in a gnuplot string (titles, labels, file names) is
// quoted by the builder, so a title or a path cannot run a shell command. Drawing it is
// gnuplot_run.hpp's job.
//
//   GnuplotScript gp;
//   gp.comment("Made by icosa; rerun with `gnuplot curve.gp`")
//       .png_terminal(900, 600)                      // set terminal pngcairo size 900,600
//       .output("curve.png")                        // set output 'curve.png'
//       .set("datafile separator ','")              // any setting, as gnuplot spells it
//       .set_text("xlabel", "episodes")             // set xlabel 'episodes'
//       .plot({PlotSeries::file("curve.csv", "using 2:3 skip 1 with lines").titled("best"),
//              PlotSeries::same_file("using 2:4 skip 1 with lines").titled("mean"),
//              PlotSeries::rows({"15,0", "0,15"}, "using 1:2 with points")});
//   write_file_atomically(dir / "curve.gp", gp.text());
//
// A script may hold several plots (one per `output`), multiplot layouts, objects and
// variables: set(), unset() and command() take any gnuplot line as it is.

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace icosa::coordination::experiments {

// "text" as a gnuplot string: single-quoted (gnuplot runs `commands` inside double quotes),
// a quote inside doubled, line breaks turned into spaces.
std::string gnuplot_string(const std::string& text);

// One element of a plot command: where its points come from, how they are drawn (gnuplot's
// own words: "index 1 using 1:2 skip 1 with lines lw 2"), and its legend entry.
class PlotSeries {
 public:
  // Points from a data file (quoted in the script; relative to the folder gnuplot runs in).
  static PlotSeries file(const std::string& name, std::string how);
  // Points from the file of the series before ('' in gnuplot).
  static PlotSeries same_file(std::string how);
  // Points written into the script after the plot command ('-' in gnuplot): one row a line.
  static PlotSeries rows(std::vector<std::string> rows, std::string how);
  // A function or a variable instead of points ("sin(x)", "INTACT").
  static PlotSeries expression(std::string expression, std::string how);

  PlotSeries& titled(const std::string& text);            // title 'text'
  PlotSeries& titled_by(std::string gnuplot_expression);  // title n.' %' (computed by gnuplot)
  // Draws the series once per value: for [n in "0 10 50"] (the loop header without "for").
  PlotSeries& for_each(std::string iteration);

  std::string text() const;  // the element as the plot command holds it
  const std::vector<std::string>& inline_rows() const { return rows_; }

 private:
  std::string iteration_, source_, how_, title_ = "notitle";
  std::vector<std::string> rows_;
};

class GnuplotScript {
 public:
  GnuplotScript& comment(std::string_view text);  // "# text", one per line of text
  // set terminal pngcairo [noenhanced] size WIDTH,HEIGHT [font 'FONT']: `font` e.g.
  // "Sans,11" (empty: gnuplot's default); not `enhanced`: no ^ _ { } markup in titles (names
  // shown as they are).
  GnuplotScript& png_terminal(int width, int height, const std::string& font = {},
                              bool enhanced = true);
  GnuplotScript& output(const std::string& file);  // set output 'file'
  GnuplotScript& set(std::string_view setting);    // set <setting>
  // set <name> 'text' (title, xlabel, ylabel, y2label, ...), the text quoted.
  GnuplotScript& set_text(std::string_view name, const std::string& text);
  GnuplotScript& unset(std::string_view setting);  // unset <setting>
  GnuplotScript& command(std::string_view line);   // any other line, as it is
  // plot a, \ b, \ c; then the rows of the series that have them, each block ended by "e".
  GnuplotScript& plot(const std::vector<PlotSeries>& series);

  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

}  // namespace icosa::coordination::experiments
