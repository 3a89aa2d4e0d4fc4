// Host-side names of the tables in methods.h: parsing and printing.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/march/methods.h"

namespace isotrace {

const std::vector<std::string>& interval_test_names();
const std::vector<std::string>& refiner_names();
std::string_view name_of(IntervalTest test);
std::string_view name_of(Refiner refiner);
std::optional<IntervalTest> parse_interval_test(std::string_view name);
std::optional<Refiner> parse_refiner(std::string_view name);

}  // namespace isotrace
