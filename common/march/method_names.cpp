#include "common/march/method_names.h"

namespace isotrace {

const std::vector<std::string>& interval_test_names() {
  static const std::vector<std::string> names = {
#define ISOTRACE_NAME_ROW(name) #name,
      ISOTRACE_INTERVAL_TESTS(ISOTRACE_NAME_ROW)};
  return names;
}

const std::vector<std::string>& refiner_names() {
  static const std::vector<std::string> names = {ISOTRACE_REFINERS(ISOTRACE_NAME_ROW)};
#undef ISOTRACE_NAME_ROW
  return names;
}

std::string_view name_of(IntervalTest test) {
  return interval_test_names().at(int(test));
}
std::string_view name_of(Refiner refiner) {
  return refiner_names().at(int(refiner));
}

std::optional<IntervalTest> parse_interval_test(std::string_view name) {
  const auto& names = interval_test_names();
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return IntervalTest(i);
  return std::nullopt;
}

std::optional<Refiner> parse_refiner(std::string_view name) {
  const auto& names = refiner_names();
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return Refiner(i);
  return std::nullopt;
}

}  // namespace isotrace
