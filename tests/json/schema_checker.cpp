#include "schema_checker.h"

#include <cmath>
#include <regex>
#include <set>

namespace fxrt::test {
namespace {

using nlohmann::json;

class Checker {
public:
    explicit Checker(const json& root) : m_root(root) {}

    void check(const json& schema, const json& value, const std::string& where, std::vector<std::string>& errors) {
        if (schema.is_boolean()) {
            if (!schema.get<bool>()) errors.push_back(where + ": not allowed");
            return;
        }
        static const std::set<std::string> known = {
            "$schema", "$id", "title", "description", "$defs", "$ref", "type", "enum", "properties", "required",
            "additionalProperties", "propertyNames", "items", "minItems", "maxItems", "minimum", "maximum",
            "exclusiveMinimum", "minLength", "pattern", "oneOf", "anyOf"};
        for (const auto& [key, unused] : schema.items())
            if (!known.count(key)) errors.push_back(where + ": schema keyword '" + key + "' is not checked by the test");
        if (schema.contains("$ref")) {
            std::string ref = schema["$ref"];
            const std::string prefix = "#/$defs/";
            if (ref.rfind(prefix, 0) != 0 || !m_root["$defs"].contains(ref.substr(prefix.size()))) {
                errors.push_back(where + ": unresolvable $ref " + ref);
                return;
            }
            check(m_root["$defs"][ref.substr(prefix.size())], value, where, errors);
        }
        if (schema.contains("type") && !hasType(value, schema["type"])) {
            errors.push_back(where + ": expected type " + schema["type"].dump() + ", got " + value.dump().substr(0, 60));
            return;
        }
        if (schema.contains("enum")) {
            bool found = false;
            for (const auto& e : schema["enum"]) found = found || e == value;
            if (!found) errors.push_back(where + ": " + value.dump() + " is not one of " + schema["enum"].dump());
        }
        if (value.is_number()) {
            double v = value.get<double>();
            if (schema.contains("minimum") && v < schema["minimum"].get<double>()) errors.push_back(where + ": below minimum");
            if (schema.contains("maximum") && v > schema["maximum"].get<double>()) errors.push_back(where + ": above maximum");
            if (schema.contains("exclusiveMinimum") && v <= schema["exclusiveMinimum"].get<double>())
                errors.push_back(where + ": not above exclusiveMinimum");
        }
        if (value.is_string()) {
            const std::string& s = value.get_ref<const std::string&>();
            if (schema.contains("minLength") && s.size() < schema["minLength"].get<size_t>())
                errors.push_back(where + ": shorter than minLength");
            if (schema.contains("pattern") && !std::regex_search(s, std::regex(schema["pattern"].get<std::string>())))
                errors.push_back(where + ": \"" + s + "\" does not match " + schema["pattern"].get<std::string>());
        }
        if (value.is_array()) {
            if (schema.contains("minItems") && value.size() < schema["minItems"].get<size_t>())
                errors.push_back(where + ": fewer than minItems");
            if (schema.contains("maxItems") && value.size() > schema["maxItems"].get<size_t>())
                errors.push_back(where + ": more than maxItems");
            if (schema.contains("items"))
                for (size_t i = 0; i < value.size(); ++i)
                    check(schema["items"], value[i], where + "/" + std::to_string(i), errors);
        }
        if (value.is_object()) {
            if (schema.contains("required"))
                for (const auto& r : schema["required"])
                    if (!value.contains(r.get<std::string>()))
                        errors.push_back(where + ": missing required \"" + r.get<std::string>() + "\"");
            for (const auto& [key, member] : value.items()) {
                std::string path = where + "/" + key;
                if (schema.contains("propertyNames")) check(schema["propertyNames"], json(key), path, errors);
                if (schema.contains("properties") && schema["properties"].contains(key))
                    check(schema["properties"][key], member, path, errors);
                else if (schema.contains("additionalProperties"))
                    check(schema["additionalProperties"], member, path, errors);
            }
        }
        if (schema.contains("oneOf")) {
            size_t matches = 0;
            for (const auto& option : schema["oneOf"]) {
                std::vector<std::string> sub;
                check(option, value, where, sub);
                if (sub.empty()) ++matches;
            }
            if (matches != 1)
                errors.push_back(where + ": matches " + std::to_string(matches) + " of the oneOf alternatives, not 1");
        }
        if (schema.contains("anyOf")) {
            bool any = false;
            for (const auto& option : schema["anyOf"]) {
                std::vector<std::string> sub;
                check(option, value, where, sub);
                any = any || sub.empty();
            }
            if (!any) errors.push_back(where + ": matches none of the anyOf alternatives");
        }
    }

private:
    static bool hasOneType(const json& v, const std::string& t) {
        if (t == "object") return v.is_object();
        if (t == "array") return v.is_array();
        if (t == "string") return v.is_string();
        if (t == "boolean") return v.is_boolean();
        if (t == "null") return v.is_null();
        if (t == "number") return v.is_number();
        if (t == "integer") return v.is_number_integer() || (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>());
        return false;
    }
    static bool hasType(const json& v, const json& type) {
        if (type.is_string()) return hasOneType(v, type.get<std::string>());
        for (const auto& t : type)
            if (hasOneType(v, t.get<std::string>())) return true;
        return false;
    }

    const json& m_root;
};

}  // namespace

std::vector<std::string> validateAgainstSchema(const json& schema, const json& document) {
    std::vector<std::string> errors;
    Checker(schema).check(schema, document, "", errors);
    return errors;
}

}  // namespace fxrt::test
