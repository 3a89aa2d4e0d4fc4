// A small well-formedness check for the SVG the harness writes: every tag closed in order,
// attributes quoted, nothing after the root. Enough to catch a broken figure without an XML
// library; the SVG has no DOCTYPE, CDATA or processing instructions to worry about.
#pragma once

#include <cctype>
#include <string>
#include <vector>

namespace isotrace::testing {

// Empty when `xml` is well formed, else what is wrong and where (byte offset).
inline std::string xml_problem(const std::string& xml) {
  std::vector<std::string> open;
  size_t i = 0, roots = 0;
  auto at = [&](size_t k) { return " at byte " + std::to_string(k); };
  while (i < xml.size()) {
    if (xml[i] != '<') {
      if (open.empty() && !isspace(static_cast<unsigned char>(xml[i])))
        return "text outside the root element" + at(i);
      if (xml[i] == '&') {
        const size_t semi = xml.find(';', i);
        if (semi == std::string::npos || semi - i > 8) return "bare '&'" + at(i);
      }
      ++i;
      continue;
    }
    if (xml.compare(i, 4, "<!--") == 0) {
      const size_t end = xml.find("-->", i);
      if (end == std::string::npos) return "unterminated comment" + at(i);
      i = end + 3;
      continue;
    }
    if (xml.compare(i, 2, "<?") == 0) {
      const size_t end = xml.find("?>", i);
      if (end == std::string::npos) return "unterminated declaration" + at(i);
      i = end + 2;
      continue;
    }
    const bool closing = i + 1 < xml.size() && xml[i + 1] == '/';
    size_t k = i + (closing ? 2 : 1);
    const size_t name_start = k;
    while (k < xml.size() && (isalnum(static_cast<unsigned char>(xml[k])) || xml[k] == '-' ||
                              xml[k] == ':' || xml[k] == '_'))
      ++k;
    const std::string name = xml.substr(name_start, k - name_start);
    if (name.empty()) return "tag without a name" + at(i);
    // Attributes: name="value" pairs until '>' or '/>'.
    char quote = 0;
    bool self_closing = false;
    for (; k < xml.size(); ++k) {
      const char c = xml[k];
      if (quote) {
        if (c == quote)
          quote = 0;
        else if (c == '<')
          return "'<' inside an attribute" + at(k);
        continue;
      }
      if (c == '"' || c == '\'') {
        if (xml[k - 1] != '=') return "attribute value without '='" + at(k);
        quote = c;
      } else if (c == '>') {
        self_closing = xml[k - 1] == '/';
        break;
      } else if (c == '=' && k + 1 < xml.size() && xml[k + 1] != '"' && xml[k + 1] != '\'') {
        return "unquoted attribute" + at(k);
      }
    }
    if (k >= xml.size()) return "unterminated tag <" + name + at(i);
    if (closing) {
      if (open.empty() || open.back() != name)
        return "</" + name + "> closes " + (open.empty() ? "nothing" : "<" + open.back() + ">") +
               at(i);
      open.pop_back();
    } else if (!self_closing) {
      if (open.empty() && roots++ > 0) return "a second root element" + at(i);
      open.push_back(name);
    } else if (open.empty()) {
      return "a self-closed root" + at(i);
    }
    i = k + 1;
  }
  if (!open.empty()) return "<" + open.back() + "> never closed";
  if (roots == 0) return "no root element";
  return "";
}

}  // namespace isotrace::testing
