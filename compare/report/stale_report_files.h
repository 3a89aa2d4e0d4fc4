// A report folder used again: the files an earlier report listed in its report.json that this
// one did not write (a path dropped from --paths leaves its .exr, .png and heatmaps behind)
// would read as this run's. Only names the old report.json itself gives, plain file names in
// that folder, belong to the earlier report and are left behind when the new one takes the
// folder's place (staged_folder.h); everything else in it is the user's and is kept.
#pragma once

#include <string>
#include <vector>

namespace isotrace {

// The file names the report.json in `dir` lists (every string value that is a plain file name
// ending in .exr, .png, .svg, .md or .json); empty when there is none or it does not parse.
std::vector<std::string> files_listed_by_report(const std::string& dir);

}  // namespace isotrace
