// tests/json: a small JSON Schema checker, enough for effects/fxrt-effect.schema.json.
//
// Debian 12 ships no C++ JSON Schema validator, so the tests check documents against the
// schema with this subset of draft 2020-12: type, enum, properties, required,
// additionalProperties, propertyNames, items, minItems/maxItems, minimum/maximum,
// exclusiveMinimum, minLength, pattern, oneOf, anyOf and local $ref ("#/$defs/X").
// A keyword the checker does not know is itself reported, so the schema cannot silently
// use more than is checked.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fxrt::test {

// Every violation as "json/pointer: message"; empty when the document is valid.
std::vector<std::string> validateAgainstSchema(const nlohmann::json& schema, const nlohmann::json& document);

}  // namespace fxrt::test
