#include "compensate/spec.h"

namespace reckon::compensate {

std::unique_ptr<Compensator> parse_compensator_spec(const std::string& text, const SpecContext& context) {
  return make_compensator(parse_spec(text), context);
}

}  // namespace reckon::compensate
