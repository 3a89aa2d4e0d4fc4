// A Pareto run (pareto.h) as files: the figure (SVG, log axes, one curve per path x test x
// refiner with each point labelled by its step, and the front drawn through the optimal
// points), a CSV with one line per point and every error figure, and the JSON with all of it.
#pragma once

#include <string>
#include <vector>

#include "compare/harness/pareto.h"

namespace isotrace {

std::string pareto_svg(const ParetoResult& result);
std::string pareto_csv(const ParetoResult& result);
std::string pareto_json(const ParetoResult& result, const std::string& date);
// report.md: the figure (linked as `svg_file`), the front and every point (pareto_markdown.cpp).
std::string pareto_markdown(const ParetoResult& result, const std::string& svg_file,
                            const std::string& date);

// Writes pareto.svg, pareto.csv, pareto.json, report.md and report.html (html_page.h) into a
// staging folder that then takes `dir`'s place (staged_folder.h; `dir`'s parents are made when
// missing, other files in it are kept); returns their paths under `dir`.
std::vector<std::string> write_pareto_files(const ParetoResult& result, const std::string& dir);

}  // namespace isotrace
