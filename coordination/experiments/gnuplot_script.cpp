#include "coordination/experiments/gnuplot_script.hpp"

#include <fmt/core.h>

#include <utility>

namespace icosa::coordination::experiments {

std::string gnuplot_string(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) {
    if (c == '\'') quoted += '\'';
    quoted += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return quoted + "'";
}

PlotSeries PlotSeries::file(const std::string& name, std::string how) {
  PlotSeries series;
  series.source_ = gnuplot_string(name);
  series.how_ = std::move(how);
  return series;
}

PlotSeries PlotSeries::same_file(std::string how) {
  PlotSeries series;
  series.source_ = "''";
  series.how_ = std::move(how);
  return series;
}

PlotSeries PlotSeries::rows(std::vector<std::string> rows, std::string how) {
  PlotSeries series;
  series.source_ = "'-'";
  series.how_ = std::move(how);
  series.rows_ = std::move(rows);
  return series;
}

PlotSeries PlotSeries::expression(std::string expression, std::string how) {
  PlotSeries series;
  series.source_ = std::move(expression);
  series.how_ = std::move(how);
  return series;
}

PlotSeries& PlotSeries::titled(const std::string& text) {
  title_ = "title " + gnuplot_string(text);
  return *this;
}

PlotSeries& PlotSeries::titled_by(std::string gnuplot_expression) {
  title_ = "title " + std::move(gnuplot_expression);
  return *this;
}

PlotSeries& PlotSeries::for_each(std::string iteration) {
  iteration_ = "for " + std::move(iteration) + " ";
  return *this;
}

std::string PlotSeries::text() const {
  return iteration_ + source_ + (how_.empty() ? "" : " " + how_) + " " + title_;
}

GnuplotScript& GnuplotScript::comment(std::string_view text) {
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t end = std::min(text.find('\n', from), text.size());
    text_ += "# ";
    text_ += text.substr(from, end - from);
    text_ += '\n';
    from = end + 1;
  }
  return *this;
}

GnuplotScript& GnuplotScript::png_terminal(int width, int height, const std::string& font,
                                           bool enhanced) {
  text_ += fmt::format("set terminal pngcairo {}size {},{}", enhanced ? "" : "noenhanced ", width,
                       height);
  if (!font.empty()) text_ += " font " + gnuplot_string(font);
  text_ += '\n';
  return *this;
}

GnuplotScript& GnuplotScript::output(const std::string& file) { return set_text("output", file); }

GnuplotScript& GnuplotScript::set(std::string_view setting) {
  return command("set " + std::string(setting));
}

GnuplotScript& GnuplotScript::set_text(std::string_view name, const std::string& text) {
  return command("set " + std::string(name) + " " + gnuplot_string(text));
}

GnuplotScript& GnuplotScript::unset(std::string_view setting) {
  return command("unset " + std::string(setting));
}

GnuplotScript& GnuplotScript::command(std::string_view line) {
  text_ += line;
  text_ += '\n';
  return *this;
}

GnuplotScript& GnuplotScript::plot(const std::vector<PlotSeries>& series) {
  std::string line = "plot ";
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (i > 0) line += ", \\\n     ";
    line += series[i].text();
  }
  command(line);
  for (const PlotSeries& s : series) {
    if (s.inline_rows().empty()) continue;
    for (const std::string& row : s.inline_rows()) command(row);
    command("e");
  }
  return *this;
}

}  // namespace icosa::coordination::experiments
