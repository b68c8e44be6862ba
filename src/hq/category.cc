#include "hq/category.h"

#include "common/error.h"

namespace reckon::hq {

Category parse_category(const std::string& text, const std::string& field) {
  if (text == "A" || text == "a") return Category::A;
  if (text == "B" || text == "b") return Category::B;
  if (text == "C" || text == "c") return Category::C;
  throw InputError(field, "'" + text + "'", "unknown flight-phase category; expected A, B or C");
}

}  // namespace reckon::hq
