#pragma once
// --compensator SPEC: text -> a Compensator (compensator.h), in two steps
// that can be taken apart:
//   parse_spec(text)            spec_grammar.h: the grammar, text -> a typed,
//                               validated CompensatorSpec (compensator_spec.h)
//   make_compensator(spec, ctx) factory.h: spec -> the built design
// parse_compensator_spec() is the two in one. The grammar, its keys and
// defaults are documented in spec_grammar.h; the error-field scheme in
// compensator_spec.h.
#include <memory>
#include <string>

#include "compensate/compensator.h"
#include "compensate/compensator_spec.h"
#include "compensate/factory.h"
#include "compensate/spec_grammar.h"

namespace reckon::compensate {

// make_compensator(parse_spec(text), context). Throws InputError naming the
// field ("compensator", "compensator.KEY") and the offending value: unknown
// kind or key, a bad number, a missing file, a design that cannot be built
// (e.g. too much lead for one lead/lag stage).
std::unique_ptr<Compensator> parse_compensator_spec(const std::string& text, const SpecContext& context);

}  // namespace reckon::compensate
