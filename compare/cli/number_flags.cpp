#include "compare/cli/number_flags.h"

#include <charconv>
#include <cmath>
#include <optional>
#include <string>

#include "common/text/number_text.h"

namespace isotrace {
namespace {

// strtod's reading, all of the text consumed; nullopt for anything else. "nan" and "inf" read
// as numbers here, and are refused by the callers as not finite, with that reason.
std::optional<double> read_number(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

std::string got(const std::string& text) {
  return ", got '" + text + "'";
}

// One validator for a finite number that `accept` approves; `expected` says what is asked
// (and says "finite": "nan" and "inf" parse as numbers, so the reason must be visible).
CLI::Validator finite_number(std::string expected, std::function<bool(double)> accept) {
  return CLI::Validator(
      [expected, accept](std::string& text) -> std::string {
        const std::optional<double> v = read_number(text);
        if (!v || !std::isfinite(*v) || !accept(*v)) return "expected " + expected + got(text);
        return "";
      },
      "NUMBER");
}

}  // namespace

CLI::Validator positive_number() {
  return finite_number("a finite number greater than 0", [](double v) { return v > 0.0; });
}

CLI::Validator number_between(double lo, double hi) {
  return finite_number("a finite number from " + number_text(lo) + " to " + number_text(hi),
                       [lo, hi](double v) { return v >= lo && v <= hi; });
}

CLI::Validator whole_number_from(int lowest) {
  const std::string expected = "a whole number of at least " + std::to_string(lowest);
  return CLI::Validator(
      [expected, lowest](std::string& text) -> std::string {
        int v = 0;
        const char* end = text.data() + text.size();
        const auto [at, ec] = std::from_chars(text.data(), end, v);
        if (ec == std::errc::result_out_of_range)
          return "expected " + expected + " that fits in 32 bits" + got(text);
        if (ec != std::errc() || at != end || v < lowest) return "expected " + expected + got(text);
        return "";
      },
      "INT");
}

}  // namespace isotrace
