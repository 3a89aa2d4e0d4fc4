// report.html: the report's Markdown, which holds every table, note and
// picture, rendered as one HTML page that opens from the file system with no server and no
// network. Pictures are inside the page: PNGs as data: URIs, SVG figures inline (so that a
// browser test can measure their text); links to other files (the EXRs) stay relative. Rendering
// the Markdown, rather than writing the page a second time, keeps report.md and report.html
// saying the same thing.
//
// The Markdown is the reports' own subset: '#' headings, paragraphs, "> " notes, "- " lists,
// pipe tables (alignment row, "\|" inside cells), and inline `code`, **bold**, ![alt](file),
// [text](file) and backslash escapes (markdown_escape.h). Pictures are read only from the
// report's own files and links kept only to relative files and http(s) (page_sources.h).
#pragma once

#include <string>
#include <vector>

namespace isotrace {

// The page for `markdown`, whose pictures are the files `own_files` names in `dir`, those the
// report wrote; any other picture is shown as its alt text and never read. Throws
// isotrace::Error when an own picture is missing: a page with a broken image is not written.
std::string html_page(const std::string& title, const std::string& markdown, const std::string& dir,
                      const std::vector<std::string>& own_files);

// Writes html_page(...) to `dir`/report.html (atomically) and returns its name.
std::string write_html_report(const std::string& title, const std::string& markdown,
                              const std::string& dir, const std::vector<std::string>& own_files,
                              const std::string& name = "report.html");

// RFC 4648 base64, for data: URIs.
std::string base64(const std::string& bytes);

}  // namespace isotrace
