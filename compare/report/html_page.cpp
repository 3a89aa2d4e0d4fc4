#include "compare/report/html_page.h"

#include <filesystem>
#include <sstream>
#include <string_view>
#include <vector>

#include "compare/report/page_sources.h"
#include "compare/report/svg_parts.h"
#include "compare/report/text_file.h"

namespace isotrace {
namespace {

// Tables wide enough to scroll sideways rather than squeeze; numbers in tabular figures.
const char* const kStyle = R"(
body { font-family: "DejaVu Sans", Verdana, sans-serif; margin: 2em auto; max-width: 1200px;
       padding: 0 1em; color: #222; line-height: 1.45; }
h1 { font-size: 1.6em; } h2 { font-size: 1.3em; margin-top: 1.6em; border-bottom: 1px solid #ddd; }
h3 { font-size: 1.05em; }
.table { overflow-x: auto; margin: 0.8em 0; }
table { border-collapse: collapse; font-size: 0.88em; font-variant-numeric: tabular-nums; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; vertical-align: top; }
th { background: #f3f3f3; } tr:nth-child(even) td { background: #fafafa; }
td.r, th.r { text-align: right; }
blockquote { margin: 1em 0; padding: 0.5em 1em; background: #fff8e1; border-left: 4px solid #f0b400; }
code { background: #f3f3f3; padding: 0 0.2em; border-radius: 3px; }
img, svg { max-width: 100%; height: auto; vertical-align: top; margin: 0.2em 0.4em 0.2em 0; }
.figure { overflow-x: auto; }
)";

// XML's escaping serves HTML text and attributes alike.
using svg::escape;

bool ends_with(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// CommonMark's backslash escapes: a backslash before ASCII punctuation stands for that
// character (markdown_escape.h writes them); before anything else it is itself.
bool is_escapable(char c) {
  return c != '\0' &&
         std::string_view("!\"#$%&'()*+,-./:;<=>?@[\\]^_`{|}~").find(c) != std::string_view::npos;
}

bool is_escape_at(const std::string& s, size_t i) {
  return s[i] == '\\' && i + 1 < s.size() && is_escapable(s[i + 1]);
}

// Where `pattern` first starts at or after `from` outside a backslash escape.
size_t find_unescaped(const std::string& s, const std::string& pattern, size_t from) {
  for (size_t i = from; i < s.size(); ++i) {
    if (is_escape_at(s, i))
      ++i;
    else if (s.compare(i, pattern.size(), pattern) == 0)
      return i;
  }
  return std::string::npos;
}

// `s` with its backslash escapes resolved: the text of an alt or a link target.
std::string unescaped(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (is_escape_at(s, i)) ++i;
    out += s[i];
  }
  return out;
}

class Inline {
 public:
  Inline(const std::string& dir, const std::vector<std::string>& own_files)
      : dir_(dir), own_files_(own_files) {}

  // Inline markup of one line (or table cell) as HTML.
  std::string operator()(const std::string& s) const {
    std::string out;
    for (size_t i = 0; i < s.size();) {
      if (is_escape_at(s, i)) {
        out += escape(std::string(1, s[i + 1]));
        i += 2;
      } else if (s[i] == '`') {
        const size_t end = s.find('`', i + 1);
        if (end == std::string::npos) {
          out += "`";
          ++i;
          continue;
        }
        out += "<code>" + escape(s.substr(i + 1, end - i - 1)) + "</code>";
        i = end + 1;
      } else if (s.compare(i, 2, "**") == 0 &&
                 find_unescaped(s, "**", i + 2) != std::string::npos) {
        const size_t end = find_unescaped(s, "**", i + 2);
        out += "<strong>" + (*this)(s.substr(i + 2, end - i - 2)) + "</strong>";
        i = end + 2;
      } else if ((s[i] == '!' && s.compare(i, 2, "![") == 0) || s[i] == '[') {
        const bool image = s[i] == '!';
        const size_t open = i + (image ? 1 : 0);
        const size_t close = find_unescaped(s, "](", open);
        const size_t end = close == std::string::npos ? close : find_unescaped(s, ")", close);
        if (end == std::string::npos) {
          out += escape(std::string(1, s[i]));
          ++i;
          continue;
        }
        const std::string text = unescaped(s.substr(open + 1, close - open - 1));
        const std::string target = unescaped(s.substr(close + 2, end - close - 2));
        out += image ? picture(text, target) : link(text, target);
        i = end + 1;
      } else {
        out += escape(std::string(1, s[i]));
        ++i;
      }
    }
    return out;
  }

 private:
  // Only the report's own files are read (page_sources.h); any other picture is its alt text.
  std::string picture(const std::string& alt, const std::string& file) const {
    const PagePicture p = page_picture(dir_, file, own_files_);
    if (p.kind == PagePicture::Kind::foreign) return escape(alt);
    if (p.kind == PagePicture::Kind::linked) return link(alt, file);
    if (ends_with(file, ".svg")) {
      // Inline, with its title for screen readers; our SVGs carry no prolog and no ids.
      return "<span class=\"figure\" role=\"img\" aria-label=\"" + escape(alt) + "\" data-file=\"" +
             escape(file) + "\">" + p.bytes + "</span>";
    }
    const std::string type = ends_with(file, ".png") ? "image/png" : "application/octet-stream";
    return "<img alt=\"" + escape(alt) + "\" title=\"" + escape(file) + "\" data-file=\"" +
           escape(file) + "\" src=\"data:" + type + ";base64," + base64(p.bytes) + "\">";
  }

  // A link whose target could run or fetch something (javascript:, data:, file:) is its text.
  static std::string link(const std::string& text, const std::string& target) {
    if (!is_safe_link(target)) return escape(text);
    return "<a href=\"" + escape(target) + "\">" + escape(text) + "</a>";
  }

  std::string dir_;
  std::vector<std::string> own_files_;
};

std::vector<std::string> table_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  // Between the outer pipes. "\|" is a '|' inside the cell, as GFM reads it, code spans
  // included; any other backslash escape stays for Inline, so that "\\|" ends the cell.
  const size_t last = line.rfind('|');
  for (size_t i = 1; i < last; ++i) {
    if (line[i] == '\\' && i + 1 < last && line[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (line[i] == '\\' && i + 1 < last && is_escapable(line[i + 1])) {
      cell += line.substr(i, 2);
      ++i;
    } else if (line[i] == '|') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  cells.push_back(cell);
  for (std::string& c : cells) {
    const size_t a = c.find_first_not_of(' '), b = c.find_last_not_of(' ');
    c = a == std::string::npos ? "" : c.substr(a, b - a + 1);
  }
  return cells;
}

std::string table_html(const std::vector<std::string>& lines, const Inline& in) {
  const std::vector<std::string> header = table_cells(lines[0]);
  std::vector<bool> right;
  if (lines.size() > 1)
    for (const std::string& a : table_cells(lines[1])) right.push_back(ends_with(a, ":"));
  right.resize(header.size(), false);
  std::string out = "<div class=\"table\"><table>\n<thead><tr>";
  for (size_t k = 0; k < header.size(); ++k)
    out += std::string("<th") + (right[k] ? " class=\"r\"" : "") + ">" + in(header[k]) + "</th>";
  out += "</tr></thead>\n<tbody>\n";
  for (size_t i = 2; i < lines.size(); ++i) {
    const std::vector<std::string> cells = table_cells(lines[i]);
    out += "<tr>";
    for (size_t k = 0; k < cells.size(); ++k)
      out += std::string("<td") + (k < right.size() && right[k] ? " class=\"r\"" : "") + ">" +
             in(cells[k]) + "</td>";
    out += "</tr>\n";
  }
  return out + "</tbody></table></div>\n";
}

}  // namespace

std::string base64(const std::string& bytes) {
  static const char* const kDigits =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 |
                       (unsigned char)bytes[i + 2];
    for (int k = 3; k >= 0; --k) out += kDigits[(v >> (6 * k)) & 63];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const unsigned v = (unsigned char)bytes[i] << 16 | (two ? (unsigned char)bytes[i + 1] << 8 : 0);
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += two ? kDigits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string html_page(const std::string& title, const std::string& markdown, const std::string& dir,
                      const std::vector<std::string>& own_files) {
  const Inline in(dir, own_files);
  std::vector<std::string> lines;
  {
    std::istringstream s(markdown);
    for (std::string line; std::getline(s, line);) lines.push_back(line);
  }
  std::string body;
  for (size_t i = 0; i < lines.size();) {
    const std::string& line = lines[i];
    if (line.empty()) {
      ++i;
    } else if (line[0] == '#') {
      const size_t level = line.find_first_not_of('#');
      const std::string h = "h" + std::to_string(std::min<size_t>(level, 6));
      body += "<" + h + ">" + in(line.substr(level + 1)) + "</" + h + ">\n";
      ++i;
    } else if (line[0] == '|') {
      std::vector<std::string> rows;
      while (i < lines.size() && !lines[i].empty() && lines[i][0] == '|')
        rows.push_back(lines[i++]);
      body += table_html(rows, in);
    } else if (line.rfind("> ", 0) == 0) {
      std::string text;
      while (i < lines.size() && lines[i].rfind("> ", 0) == 0) text += lines[i++].substr(2) + " ";
      body += "<blockquote>" + in(text) + "</blockquote>\n";
    } else if (line.rfind("- ", 0) == 0) {
      body += "<ul>\n";
      while (i < lines.size() && lines[i].rfind("- ", 0) == 0)
        body += "<li>" + in(lines[i++].substr(2)) + "</li>\n";
      body += "</ul>\n";
    } else {
      std::string text;
      while (i < lines.size() && !lines[i].empty() && lines[i][0] != '#' && lines[i][0] != '|' &&
             lines[i].rfind("> ", 0) != 0 && lines[i].rfind("- ", 0) != 0)
        text += (text.empty() ? "" : " ") + lines[i++];
      body += "<p>" + in(text) + "</p>\n";
    }
  }
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
         escape(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n" + body +
         "</body>\n</html>\n";
}

std::string write_html_report(const std::string& title, const std::string& markdown,
                              const std::string& dir, const std::vector<std::string>& own_files,
                              const std::string& name) {
  write_text_file((std::filesystem::path(dir) / name).string(),
                  html_page(title, markdown, dir, own_files));
  return name;
}

}  // namespace isotrace
