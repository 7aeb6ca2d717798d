// The JSON form of an effect: loader (positioned JSON tree -> EffectDesc, every mistake a
// Diagnostic at the offending value) and writer (EffectDesc -> readable JSON).
// The shape is documented by effects/fxrt-effect.schema.json; keep the two in step (a unit
// test checks the schema's enum lists and that written effects validate against it).
#include "fxrt/parse/json_effect.h"

#include "fxrt/core/path_sandbox.h"
#include "fxrt/model/pixel_formats.h"
#include "fxrt/parse/finish_effect.h"
#include "fxrt/parse/sas_script.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fxrt/parse/hlsl_writer.h"
#include "fxrt/parse/json_document.h"
#include "fxrt/parse/preprocessor.h"

namespace fxrt {
namespace {

using json::Kind;
using json::Node;

// ---------------------------------------------------------------------------------------
// Type spellings: the HLSL way ("float4x4", "int2", "float3[4]", "sampler2D", "Texture2D").

std::string_view baseSpelling(BaseType base) {
    switch (base) {
        case BaseType::Bool: return "bool";
        case BaseType::Int: return "int";
        case BaseType::UInt: return "uint";
        case BaseType::Half: return "half";
        case BaseType::Float: return "float";
        case BaseType::Double: return "double";
        case BaseType::String: return "string";
        case BaseType::Texture: return "texture";
        case BaseType::Sampler: return "sampler";
        case BaseType::Struct: return "struct";
    }
    return "float";
}

struct KindSpelling {
    BaseType base;
    TextureKind kind;
    std::string_view text;
};

// Texture spellings follow D3D10 (Texture2D), sampler spellings D3D9 (sampler2D): the ones
// effect authors write. Matching is case-insensitive, so texture2D / TEXTURECUBE load too.
constexpr KindSpelling kKindSpellings[] = {
    {BaseType::Texture, TextureKind::Unspecified, "texture"},
    {BaseType::Texture, TextureKind::Texture1D, "Texture1D"},
    {BaseType::Texture, TextureKind::Texture2D, "Texture2D"},
    {BaseType::Texture, TextureKind::Texture3D, "Texture3D"},
    {BaseType::Texture, TextureKind::TextureCube, "TextureCube"},
    {BaseType::Texture, TextureKind::Texture2DArray, "Texture2DArray"},
    {BaseType::Sampler, TextureKind::Unspecified, "sampler"},
    {BaseType::Sampler, TextureKind::Texture1D, "sampler1D"},
    {BaseType::Sampler, TextureKind::Texture2D, "sampler2D"},
    {BaseType::Sampler, TextureKind::Texture3D, "sampler3D"},
    {BaseType::Sampler, TextureKind::TextureCube, "samplerCUBE"},
    {BaseType::Sampler, TextureKind::Texture2DArray, "sampler2DArray"},
};

std::string typeSpelling(const ValueType& type) {
    std::string out;
    bool spelled = false;
    if (type.base == BaseType::Texture || type.base == BaseType::Sampler) {
        for (const auto& s : kKindSpellings)
            if (s.base == type.base && s.kind == type.textureKind) {
                out = std::string(s.text);
                spelled = true;
            }
    }
    if (!spelled) {
        out = std::string(baseSpelling(type.base));
        if (type.rows > 1) out += fmt::format("{}x{}", type.rows, type.columns);
        else if (type.columns > 1) out += fmt::format("{}", type.columns);
    }
    if (type.arraySize > 0) out += fmt::format("[{}]", type.arraySize);
    return out;
}

std::vector<std::string_view> typeExamples() {
    return {"bool", "int", "uint", "half", "float", "double", "float3", "float4x4", "string",
            "texture", "Texture2D", "TextureCube", "sampler2D", "samplerCUBE", "struct", "float4[8]"};
}

std::optional<ValueType> parseTypeSpelling(std::string_view text, uint32_t maxArraySize, std::string& error) {
    ValueType type;
    std::string_view body = text;
    if (!body.empty() && body.back() == ']') {
        auto open = body.rfind('[');
        if (open == std::string_view::npos) return std::nullopt;
        std::string_view digits = body.substr(open + 1, body.size() - open - 2);
        uint64_t n = 0;
        auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
        if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size() || n == 0) return std::nullopt;
        if (n > maxArraySize) {
            error = fmt::format("array size {} is over the limit of {}", n, maxArraySize);
            return std::nullopt;
        }
        type.arraySize = static_cast<uint32_t>(n);
        body = body.substr(0, open);
    }
    for (const auto& s : kKindSpellings)
        if (equalsIgnoreCase(s.text, body)) {
            type.base = s.base;
            type.textureKind = s.kind;
            return type;
        }
    for (BaseType base : {BaseType::Bool, BaseType::Int, BaseType::UInt, BaseType::Half, BaseType::Float,
                          BaseType::Double, BaseType::String, BaseType::Struct}) {
        std::string_view name = baseSpelling(base);
        if (body.substr(0, name.size()) != name) continue;
        std::string_view dims = body.substr(name.size());
        // "uint" starts with "int"? no: match the longest name by requiring dims be digits/x.
        if (!dims.empty() && !(dims[0] >= '1' && dims[0] <= '4')) continue;
        type.base = base;
        bool numeric = base != BaseType::String && base != BaseType::Struct;
        if (dims.empty()) return type;
        if (!numeric) return std::nullopt;
        if (dims.size() == 1) {
            type.columns = static_cast<uint8_t>(dims[0] - '0');
            return type;
        }
        if (dims.size() == 3 && dims[1] == 'x' && dims[2] >= '1' && dims[2] <= '4') {
            type.rows = static_cast<uint8_t>(dims[0] - '0');
            type.columns = static_cast<uint8_t>(dims[2] - '0');
            return type;
        }
        return std::nullopt;
    }
    return std::nullopt;
}

// ---------------------------------------------------------------------------------------
// Enum names for messages.

template <class E> constexpr std::string_view enumTypeName();
template <> constexpr std::string_view enumTypeName<TextureKind>() { return "texture kind"; }
template <> constexpr std::string_view enumTypeName<RenderTargetKind>() { return "render target kind"; }
template <> constexpr std::string_view enumTypeName<PixelFormat>() { return "pixel format"; }
template <> constexpr std::string_view enumTypeName<Filter>() { return "filter"; }
template <> constexpr std::string_view enumTypeName<AddressMode>() { return "address mode"; }
template <> constexpr std::string_view enumTypeName<CompareFunc>() { return "compare function"; }
template <> constexpr std::string_view enumTypeName<CullMode>() { return "cull mode"; }
template <> constexpr std::string_view enumTypeName<FillMode>() { return "fill mode"; }
template <> constexpr std::string_view enumTypeName<Blend>() { return "blend factor"; }
template <> constexpr std::string_view enumTypeName<BlendOp>() { return "blend operation"; }
template <> constexpr std::string_view enumTypeName<StencilOp>() { return "stencil operation"; }
template <> constexpr std::string_view enumTypeName<ShaderStage>() { return "shader stage"; }
template <> constexpr std::string_view enumTypeName<ShaderSourceKind>() { return "shader source kind"; }
template <> constexpr std::string_view enumTypeName<TechniqueSyntax>() { return "technique syntax"; }

std::string joinNames(const std::vector<std::string_view>& names) {
    std::string out;
    for (size_t i = 0; i < names.size(); ++i) {
        if (i) out += ", ";
        out += names[i];
    }
    return out;
}

bool isIdentifier(std::string_view s) {
    if (s.empty()) return false;
    for (size_t i = 0; i < s.size(); ++i) {
        char c = s[i];
        bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
        bool digit = c >= '0' && c <= '9';
        if (!(alpha || (i > 0 && digit))) return false;
    }
    return true;
}

// ---------------------------------------------------------------------------------------
// Loader.

class JsonEffectLoader {
public:
    JsonEffectLoader(const std::string& path, const LoadOptions& options, Diagnostics& diagnostics)
        : m_path(path), m_options(options), m_limits(options.limits), m_diagnostics(diagnostics) {
        m_fileSystem = options.fileSystem ? options.fileSystem : &m_disk;
    }

    std::optional<EffectDesc> load(std::string_view text) {
        if (text.size() > m_limits.maxFileBytes) {
            m_diagnostics.error({m_path, 0, 0}, fmt::format("file is {} bytes, over the limit of {}", text.size(),
                                                            m_limits.maxFileBytes));
            return std::nullopt;
        }
        json::ParseLimits parseLimits;
        parseLimits.maxDepth = std::max<uint32_t>(m_limits.maxNestingDepth, 1);
        parseLimits.maxStringBytes = m_limits.maxStringBytes;
        auto parsed = json::parse(text, parseLimits);
        if (parsed.error) {
            m_diagnostics.error(at(parsed.error->position), "malformed JSON: " + parsed.error->message);
            return std::nullopt;
        }
        const Node& root = *parsed.root;
        EffectDesc effect;
        effect.path = m_path;
        if (expectKind(root, Kind::Object, "the effect")) readEffect(root, effect);
        if (m_failed) return std::nullopt;
        return effect;
    }

private:
    SourceLocation at(json::Position p) const { return {m_path, p.line, p.column}; }

    void error(json::Position p, std::string message) {
        m_failed = true;
        m_diagnostics.error(at(p), std::move(message));
    }

    bool expectKind(const Node& node, Kind kind, std::string_view what) {
        if (node.kind == kind) return true;
        error(node.position, fmt::format("{} must be {}, not {}", what, json::toString(kind), json::toString(node.kind)));
        return false;
    }

    // Every key must be one the format knows; a typo is an error with a suggestion, never
    // silently ignored (it would drop a state the author meant to set).
    void checkKeys(const Node& object, std::initializer_list<std::string_view> allowed, std::string_view what) {
        std::vector<std::string_view> candidates(allowed);
        for (const auto& m : object.members) {
            if (std::find(candidates.begin(), candidates.end(), m.key) != candidates.end()) continue;
            std::string message = fmt::format("unknown key \"{}\" in {}", m.key, what);
            std::string suggestion = closestMatch(m.key, candidates);
            if (!suggestion.empty()) message += fmt::format(" (did you mean \"{}\"?)", suggestion);
            else message += fmt::format(" (known keys: {})", joinNames(candidates));
            error(m.keyPosition, std::move(message));
        }
    }

    std::optional<std::string> readString(const Node& node, std::string_view what) {
        if (!expectKind(node, Kind::String, what)) return std::nullopt;
        return node.text;
    }

    std::optional<std::string> readName(const Node& object, std::string_view what, bool identifier) {
        const auto* m = object.find("name");
        if (!m) {
            error(object.position, fmt::format("{} needs a \"name\"", what));
            return std::nullopt;
        }
        auto name = readString(m->value, fmt::format("the name of {}", what));
        if (name && identifier && !isIdentifier(*name)) {
            error(m->value.position, fmt::format("\"{}\" is not a valid HLSL identifier for {}", *name, what));
            return std::nullopt;
        }
        return name;
    }

    std::optional<bool> readBool(const Node& node, std::string_view what) {
        if (!expectKind(node, Kind::Bool, what)) return std::nullopt;
        return node.boolean;
    }

    std::optional<double> readNumber(const Node& node, std::string_view what) {
        if (!expectKind(node, Kind::Number, what)) return std::nullopt;
        return node.number;
    }

    std::optional<float> readFloat(const Node& node, std::string_view what) {
        auto v = readNumber(node, what);
        if (!v) return std::nullopt;
        if (std::fabs(*v) > std::numeric_limits<float>::max()) {
            error(node.position, fmt::format("{} is out of the range of a float", what));
            return std::nullopt;
        }
        return static_cast<float>(*v);
    }

    std::optional<int64_t> readInteger(const Node& node, std::string_view what, int64_t min, int64_t max) {
        auto v = readNumber(node, what);
        if (!v) return std::nullopt;
        if (*v != std::floor(*v)) {
            error(node.position, fmt::format("{} must be a whole number", what));
            return std::nullopt;
        }
        if (*v < static_cast<double>(min) || *v > static_cast<double>(max)) {
            error(node.position, fmt::format("{} must be between {} and {}", what, min, max));
            return std::nullopt;
        }
        return static_cast<int64_t>(*v);
    }

    template <class E> std::optional<E> readEnum(const Node& node, std::string_view what) {
        if (!expectKind(node, Kind::String, what)) return std::nullopt;
        if (auto v = enumFromString<E>(node.text)) return v;
        auto names = enumNames<E>();
        std::string message = fmt::format("unknown {} \"{}\" for {}", enumTypeName<E>(), node.text, what);
        std::string suggestion = closestMatch(node.text, names);
        if (!suggestion.empty()) message += fmt::format(" (did you mean \"{}\"?)", suggestion);
        message += fmt::format("; valid: {}", joinNames(names));
        error(node.position, std::move(message));
        return std::nullopt;
    }

    std::optional<std::array<float, 4>> readColor(const Node& node, std::string_view what) {
        if (!expectKind(node, Kind::Array, what)) return std::nullopt;
        if (node.items.size() != 4) {
            error(node.position, fmt::format("{} must have 4 numbers [r, g, b, a], not {}", what, node.items.size()));
            return std::nullopt;
        }
        std::array<float, 4> out{};
        for (size_t i = 0; i < 4; ++i) {
            auto v = readFloat(node.items[i], what);
            if (!v) return std::nullopt;
            out[i] = *v;
        }
        return out;
    }

    template <class T, class F> void optionalField(const Node& object, std::string_view key, std::optional<T>& out, F read) {
        if (const auto* m = object.find(key)) {
            if (auto v = read(m->value)) out = static_cast<T>(*v);
        }
    }

    template <class E> void enumField(const Node& object, std::string_view key, std::optional<E>& out) {
        optionalField(object, key, out, [&](const Node& n) { return readEnum<E>(n, fmt::format("\"{}\"", key)); });
    }
    void boolField(const Node& object, std::string_view key, std::optional<bool>& out) {
        optionalField(object, key, out, [&](const Node& n) { return readBool(n, fmt::format("\"{}\"", key)); });
    }
    void floatField(const Node& object, std::string_view key, std::optional<float>& out) {
        optionalField(object, key, out, [&](const Node& n) { return readFloat(n, fmt::format("\"{}\"", key)); });
    }
    template <class T> void uintField(const Node& object, std::string_view key, std::optional<T>& out, int64_t max) {
        optionalField(object, key, out, [&](const Node& n) { return readInteger(n, fmt::format("\"{}\"", key), 0, max); });
    }
    void colorField(const Node& object, std::string_view key, std::optional<std::array<float, 4>>& out) {
        optionalField(object, key, out, [&](const Node& n) { return readColor(n, fmt::format("\"{}\"", key)); });
    }

    const Node* arrayField(const Node& object, std::string_view key, uint64_t limit, std::string_view limitWhat) {
        const auto* m = object.find(key);
        if (!m || !expectKind(m->value, Kind::Array, fmt::format("\"{}\"", key))) return nullptr;
        if (m->value.items.size() > limit) {
            error(m->value.position, fmt::format("{} {} are over the limit of {}", m->value.items.size(), limitWhat, limit));
            return nullptr;
        }
        return &m->value;
    }

    // --- values ----------------------------------------------------------------------

    // A number slot also takes "inf", "-inf" and "nan": JSON has no spelling for them, and a
    // .fx default can hold them.
    bool appendNumbers(const Node& node, const ValueType& type, std::vector<double>& out, uint32_t depth) {
        switch (node.kind) {
            case Kind::Number: out.push_back(node.number); return true;
            case Kind::Bool: out.push_back(node.boolean ? 1.0 : 0.0); return true;
            case Kind::String:
                if (node.text == "inf") out.push_back(std::numeric_limits<double>::infinity());
                else if (node.text == "-inf") out.push_back(-std::numeric_limits<double>::infinity());
                else if (node.text == "nan") out.push_back(std::numeric_limits<double>::quiet_NaN());
                else break;
                return true;
            case Kind::Array:
                if (depth >= 2) break;  // [[row], [row]] at most
                for (const auto& item : node.items)
                    if (!appendNumbers(item, type, out, depth + 1)) return false;
                return true;
            default: break;
        }
        error(node.position, fmt::format("a {} value takes numbers (nested at most as rows), not {}",
                                         typeSpelling(type), json::toString(node.kind)));
        return false;
    }

    std::optional<Value> readValue(const Node& node, const ValueType& type) {
        Value value;
        value.type = type;
        if (node.kind == Kind::Object) {
            // The general form, for a value with both numbers and text.
            checkKeys(node, {"numbers", "text"}, "a value");
            if (const auto* m = node.find("numbers"))
                if (expectKind(m->value, Kind::Array, "\"numbers\""))
                    for (const auto& item : m->value.items)
                        if (!appendNumbers(item, type, value.numbers, 2)) return std::nullopt;
            if (const auto* m = node.find("text")) {
                auto text = readString(m->value, "\"text\"");
                if (!text) return std::nullopt;
                value.text = *text;
            }
            return value;
        }
        if (type.base == BaseType::String) {
            auto text = readString(node, "a string value");
            if (!text) return std::nullopt;
            value.text = *text;
            return value;
        }
        if (!type.isNumeric() && node.kind == Kind::String) {
            value.text = node.text;
            return value;
        }
        if (!appendNumbers(node, type, value.numbers, 0)) return std::nullopt;
        if (type.isNumeric() && value.numbers.size() > type.componentCount()) {
            error(node.position, fmt::format("{} numbers for a {} (it holds {})", value.numbers.size(), typeSpelling(type),
                                             type.componentCount()));
            return std::nullopt;
        }
        return value;
    }

    std::optional<ValueType> readType(const Node& node) {
        if (!expectKind(node, Kind::String, "\"type\"")) return std::nullopt;
        std::string detail;
        auto type = parseTypeSpelling(node.text, m_limits.maxArraySize, detail);
        if (!type) {
            if (detail.empty())
                detail = fmt::format("unknown type \"{}\" (HLSL spellings such as {})", node.text, joinNames(typeExamples()));
            error(node.position, detail);
        }
        return type;
    }

    std::vector<Annotation> readAnnotations(const Node& owner) {
        std::vector<Annotation> out;
        const Node* list = arrayField(owner, "annotations", m_limits.maxAnnotationsPerItem, "annotations");
        if (!list) return out;
        for (const auto& item : list->items) {
            if (!expectKind(item, Kind::Object, "an annotation")) continue;
            checkKeys(item, {"name", "type", "value"}, "an annotation");
            Annotation a;
            a.location = at(item.position);
            auto name = readName(item, "an annotation", true);
            const auto* typeMember = item.find("type");
            const auto* valueMember = item.find("value");
            if (!typeMember) error(item.position, "an annotation needs a \"type\" (\"string\", \"float\", \"int2\", ...)");
            if (!valueMember) error(item.position, "an annotation needs a \"value\"");
            if (!name || !typeMember || !valueMember) continue;
            auto type = readType(typeMember->value);
            if (!type) continue;
            auto value = readValue(valueMember->value, *type);
            if (!value) continue;
            a.name = *name;
            a.value = std::move(*value);
            out.push_back(std::move(a));
        }
        return out;
    }

    // --- sections --------------------------------------------------------------------

    void readEffect(const Node& root, EffectDesc& effect) {
        checkKeys(root, {"$schema", "defines", "annotations", "parameters", "textures", "samplers", "techniques", "hlsl"},
                  "the effect");
        if (const auto* m = root.find("$schema")) readString(m->value, "\"$schema\"");
        if (const Node* list = arrayField(root, "defines", m_limits.maxParameters, "defines"))
            for (const auto& item : list->items)
                if (auto d = readString(item, "a define (\"NAME\" or \"NAME=VALUE\")")) effect.defines.push_back(*d);
        for (const auto& d : m_options.defines)
            if (std::find(effect.defines.begin(), effect.defines.end(), d) == effect.defines.end())
                effect.defines.push_back(d);
        effect.annotations = readAnnotations(root);

        if (const Node* list = arrayField(root, "parameters", m_limits.maxParameters, "parameters"))
            for (const auto& item : list->items) readParameter(item, effect);
        if (const Node* list = arrayField(root, "textures", m_limits.maxParameters, "textures"))
            for (const auto& item : list->items) readTexture(item, effect);
        if (const Node* list = arrayField(root, "samplers", m_limits.maxParameters, "samplers"))
            for (const auto& item : list->items) readSampler(item, effect);
        if (const Node* list = arrayField(root, "techniques", m_limits.maxTechniques, "techniques"))
            for (const auto& item : list->items) readTechnique(item, effect);
        if (const auto* m = root.find("hlsl")) readHlsl(m->value, effect.hlsl);
        else if (!m_path.empty()) effect.hlsl.files.push_back(m_path);
    }

    template <class T>
    bool checkUnique(const std::vector<T>& existing, const std::string& name, const Node& object, std::string_view what) {
        for (const auto& e : existing)
            if (e.name == name) {
                const auto* m = object.find("name");
                error(m ? m->value.position : object.position,
                      fmt::format("{} \"{}\" is declared twice (first at line {})", what, name, e.location.line));
                return false;
            }
        return true;
    }

    void readParameter(const Node& item, EffectDesc& effect) {
        if (!expectKind(item, Kind::Object, "a parameter")) return;
        checkKeys(item, {"name", "type", "semantic", "annotations", "default", "shared", "constantBuffer"}, "a parameter");
        ParameterDesc p;
        p.location = at(item.position);
        auto name = readName(item, "a parameter", true);
        if (name && !checkUnique(effect.parameters, *name, item, "parameter")) name.reset();
        const auto* typeMember = item.find("type");
        if (!typeMember) error(item.position, "a parameter needs a \"type\" (\"float4x4\", \"float3\", ...)");
        std::optional<ValueType> type;
        if (typeMember) type = readType(typeMember->value);
        if (const auto* m = item.find("semantic"))
            if (auto s = readString(m->value, "\"semantic\"")) p.semantic = *s;
        if (const auto* m = item.find("constantBuffer"))
            if (auto s = readString(m->value, "\"constantBuffer\"")) p.constantBuffer = *s;
        if (const auto* m = item.find("shared"))
            if (auto b = readBool(m->value, "\"shared\"")) p.shared = *b;
        p.annotations = readAnnotations(item);
        if (type)
            if (const auto* m = item.find("default")) p.defaultValue = readValue(m->value, *type);
        if (!name || !type) return;
        p.name = *name;
        p.type = *type;
        effect.parameters.push_back(std::move(p));
    }

    void readTexture(const Node& item, EffectDesc& effect) {
        if (!expectKind(item, Kind::Object, "a texture")) return;
        checkKeys(item, {"name", "kind", "semantic", "annotations", "file", "renderTarget"}, "a texture");
        TextureDesc t;
        t.location = at(item.position);
        auto name = readName(item, "a texture", true);
        if (name && !checkUnique(effect.textures, *name, item, "texture")) name.reset();
        std::optional<TextureKind> kind;
        enumField(item, "kind", kind);
        if (kind) t.kind = *kind;
        if (const auto* m = item.find("semantic"))
            if (auto s = readString(m->value, "\"semantic\"")) t.semantic = *s;
        if (const auto* m = item.find("file"))
            if (auto s = readString(m->value, "\"file\"")) t.resourceFile = *s;
        t.annotations = readAnnotations(item);
        if (const auto* m = item.find("renderTarget")) t.renderTarget = readRenderTarget(m->value);
        if (!name) return;
        t.name = *name;
        effect.textures.push_back(std::move(t));
    }

    std::optional<std::array<double, 2>> readPair(const Node& node, std::string_view what) {
        if (!expectKind(node, Kind::Array, what)) return std::nullopt;
        if (node.items.size() != 2) {
            error(node.position, fmt::format("{} must have 2 numbers, not {}", what, node.items.size()));
            return std::nullopt;
        }
        std::array<double, 2> out{};
        for (size_t i = 0; i < 2; ++i) {
            auto v = readNumber(node.items[i], what);
            if (!v) return std::nullopt;
            out[i] = *v;
        }
        return out;
    }

    std::optional<RenderTargetDesc> readRenderTarget(const Node& node) {
        if (!expectKind(node, Kind::Object, "\"renderTarget\"")) return std::nullopt;
        checkKeys(node, {"kind", "format", "size", "viewportRatio", "layers", "mipLevels"}, "a render target");
        RenderTargetDesc rt;
        std::optional<PixelFormat> format;
        std::optional<RenderTargetKind> kind;
        enumField(node, "format", format);
        enumField(node, "kind", kind);
        if (!node.find("format")) error(node.position, "a render target needs a \"format\"");
        if (!format) return std::nullopt;
        rt.format = *format;
        rt.kind = kind ? *kind : (isDepthFormat(*format) ? RenderTargetKind::DepthStencil : RenderTargetKind::Color);
        if ((rt.kind == RenderTargetKind::DepthStencil) != isDepthFormat(*format)) {
            error(node.find("format")->value.position,
                  fmt::format("format {} does not fit a {} render target", toString(*format), toString(rt.kind)));
            return std::nullopt;
        }
        const uint32_t maxDim = m_limits.maxTextureDimension;
        if (const auto* m = node.find("size")) {
            auto size = readPair(m->value, "\"size\" [width, height]");
            if (!size) return std::nullopt;
            for (double d : *size)
                if (d != std::floor(d) || d < 1 || d > maxDim) {
                    error(m->value.position, fmt::format("render target size must be whole numbers from 1 to {}", maxDim));
                    return std::nullopt;
                }
            rt.width = static_cast<uint32_t>((*size)[0]);
            rt.height = static_cast<uint32_t>((*size)[1]);
        }
        if (const auto* m = node.find("viewportRatio")) {
            auto ratio = readPair(m->value, "\"viewportRatio\" [x, y]");
            if (!ratio) return std::nullopt;
            for (double d : *ratio)
                if (!(d > 0 && d <= 16)) {
                    error(m->value.position, "a viewport ratio must be above 0 and at most 16");
                    return std::nullopt;
                }
            rt.viewportRatio[0] = static_cast<float>((*ratio)[0]);
            rt.viewportRatio[1] = static_cast<float>((*ratio)[1]);
            rt.sizeFromViewport = true;
        }
        std::optional<uint32_t> layers, mips;
        uintField(node, "layers", layers, std::min<int64_t>(m_limits.maxArraySize, 2048));
        uintField(node, "mipLevels", mips, 32);
        if (layers) {
            if (*layers == 0) error(node.find("layers")->value.position, "\"layers\" must be at least 1");
            else rt.layers = *layers;
        }
        if (mips) {
            if (*mips == 0) error(node.find("mipLevels")->value.position, "\"mipLevels\" must be at least 1");
            else rt.mipLevels = *mips;
        }
        return rt;  // sizes against the byte budget: finishEffect
    }

    std::vector<std::string_view> textureNames(const EffectDesc& effect) const {
        std::vector<std::string_view> names;
        for (const auto& t : effect.textures) names.push_back(t.name);
        return names;
    }

    uint32_t resolveTexture(const Node& node, const EffectDesc& effect, std::string_view what) {
        if (!expectKind(node, Kind::String, what)) return kNoIndex;
        uint32_t index = effect.findTexture(node.text);
        if (index != kNoIndex) return index;
        std::string message = fmt::format("{} names texture \"{}\", which the effect does not declare", what, node.text);
        std::string suggestion = closestMatch(node.text, textureNames(effect));
        if (!suggestion.empty()) message += fmt::format(" (did you mean \"{}\"?)", suggestion);
        error(node.position, std::move(message));
        return kNoIndex;
    }

    void readSampler(const Node& item, EffectDesc& effect) {
        if (!expectKind(item, Kind::Object, "a sampler")) return;
        checkKeys(item,
                  {"name", "kind", "d3d10SamplerState", "texture", "minFilter", "magFilter", "mipFilter", "addressU",
                   "addressV", "addressW", "borderColor", "maxAnisotropy", "mipLodBias", "maxMipLevel", "comparisonFunc",
                   "minLod", "maxLod", "srgbTexture", "annotations"},
                  "a sampler");
        SamplerDesc s;
        s.location = at(item.position);
        auto name = readName(item, "a sampler", true);
        if (name && !checkUnique(effect.samplers, *name, item, "sampler")) name.reset();
        std::optional<TextureKind> kind;
        enumField(item, "kind", kind);
        if (kind) s.kind = *kind;
        if (const auto* m = item.find("d3d10SamplerState"))
            if (auto b = readBool(m->value, "\"d3d10SamplerState\"")) s.d3d10SamplerState = *b;
        if (const auto* m = item.find("texture")) s.texture = resolveTexture(m->value, effect, "the sampler's \"texture\"");
        enumField(item, "minFilter", s.minFilter);
        enumField(item, "magFilter", s.magFilter);
        enumField(item, "mipFilter", s.mipFilter);
        enumField(item, "addressU", s.addressU);
        enumField(item, "addressV", s.addressV);
        enumField(item, "addressW", s.addressW);
        colorField(item, "borderColor", s.borderColor);
        uintField(item, "maxAnisotropy", s.maxAnisotropy, 16);
        floatField(item, "mipLodBias", s.mipLodBias);
        uintField(item, "maxMipLevel", s.maxMipLevel, 32);
        enumField(item, "comparisonFunc", s.comparisonFunc);
        floatField(item, "minLod", s.minLod);
        floatField(item, "maxLod", s.maxLod);
        boolField(item, "srgbTexture", s.srgbTexture);
        s.annotations = readAnnotations(item);
        if (!name) return;
        s.name = *name;
        effect.samplers.push_back(std::move(s));
    }

    void readTechnique(const Node& item, EffectDesc& effect) {
        if (!expectKind(item, Kind::Object, "a technique")) return;
        checkKeys(item, {"name", "syntax", "annotations", "passes"}, "a technique");
        TechniqueDesc t;
        t.location = at(item.position);
        if (const auto* m = item.find("name"))
            if (auto s = readString(m->value, "the technique's \"name\"")) t.name = *s;
        std::optional<TechniqueSyntax> syntax;
        enumField(item, "syntax", syntax);
        if (syntax) t.syntax = *syntax;
        t.annotations = readAnnotations(item);
        if (const Node* list = arrayField(item, "passes", m_limits.maxPassesPerTechnique, "passes"))
            for (const auto& p : list->items) readPass(p, effect, t);
        effect.techniques.push_back(std::move(t));
    }

    void readPass(const Node& item, const EffectDesc& effect, TechniqueDesc& technique) {
        if (!expectKind(item, Kind::Object, "a pass")) return;
        checkKeys(item, {"name", "annotations", "shaders", "renderState", "targets", "unsupported"}, "a pass");
        PassDesc p;
        p.location = at(item.position);
        if (const auto* m = item.find("name"))
            if (auto s = readString(m->value, "the pass's \"name\"")) p.name = *s;
        p.annotations = readAnnotations(item);
        if (const auto* m = item.find("shaders")) readShaders(m->value, p);
        if (const auto* m = item.find("renderState")) readRenderState(m->value, p.renderState);
        if (const auto* m = item.find("targets")) p.targets = readTargets(m->value, effect);
        if (const Node* list = arrayField(item, "unsupported", m_limits.maxAnnotationsPerItem, "unsupported reasons"))
            for (const auto& r : list->items)
                if (auto s = readString(r, "an unsupported reason")) p.unsupported.push_back({at(r.position), *s});
        technique.passes.push_back(std::move(p));
    }

    void readShaders(const Node& node, PassDesc& pass) {
        if (!expectKind(node, Kind::Object, "\"shaders\"")) return;
        auto stages = enumNames<ShaderStage>();
        for (const auto& m : node.members) {
            auto stage = enumFromString<ShaderStage>(m.key);
            if (!stage || m.key != toString(*stage)) {
                std::string message = fmt::format("unknown shader stage \"{}\"", m.key);
                std::string suggestion = closestMatch(m.key, stages);
                if (!suggestion.empty()) message += fmt::format(" (did you mean \"{}\"?)", suggestion);
                message += fmt::format("; valid: {}", joinNames(stages));
                error(m.keyPosition, std::move(message));
                continue;
            }
            ShaderDesc s;
            s.stage = *stage;
            s.location = at(m.value.position);
            if (m.value.kind == Kind::Null) {
                s.kind = ShaderSourceKind::Null;  // `PixelShader = NULL;`
                pass.shaders.push_back(std::move(s));
                continue;
            }
            if (!expectKind(m.value, Kind::Object, fmt::format("shader \"{}\"", m.key))) continue;
            checkKeys(m.value, {"kind", "entry", "profile", "args"}, "a shader");
            std::optional<ShaderSourceKind> kind;
            enumField(m.value, "kind", kind);
            if (kind) s.kind = *kind;
            if (const auto* e = m.value.find("entry"))
                if (auto v = readString(e->value, "\"entry\"")) s.entryPoint = *v;
            if (const auto* e = m.value.find("profile"))
                if (auto v = readString(e->value, "\"profile\"")) {
                    s.profile = *v;
                    s.resolvedProfile = parseShaderProfile(s.profile);
                }
            if (const Node* args = arrayField(m.value, "args", 256, "entry point arguments"))
                for (const auto& a : args->items)
                    if (auto v = readString(a, "an entry point argument (an HLSL expression)"))
                        s.uniformArguments.push_back(*v);
            // An empty entry is legal: the .fx parser keeps `VertexShader = (vsArray[i]);` that
            // way, with an "unsupported" reason on the pass.
            pass.shaders.push_back(std::move(s));
        }
    }

    void readStencilFace(const Node& object, std::string_view key, StencilFace& face) {
        const auto* m = object.find(key);
        if (!m || !expectKind(m->value, Kind::Object, fmt::format("\"{}\"", key))) return;
        checkKeys(m->value, {"func", "fail", "depthFail", "pass"}, "a stencil face");
        enumField(m->value, "func", face.func);
        enumField(m->value, "fail", face.fail);
        enumField(m->value, "depthFail", face.depthFail);
        enumField(m->value, "pass", face.pass);
    }

    void readRenderState(const Node& node, RenderState& rs) {
        if (!expectKind(node, Kind::Object, "\"renderState\"")) return;
        checkKeys(node,
                  {"cullMode", "fillMode", "zEnable", "zWriteEnable", "zFunc", "depthBias", "slopeScaleDepthBias",
                   "depthClipEnable", "scissorTestEnable", "alphaBlendEnable", "separateAlphaBlendEnable", "srcBlend",
                   "destBlend", "srcBlendAlpha", "destBlendAlpha", "blendOp", "blendOpAlpha", "blendFactor",
                   "colorWriteMask", "alphaToCoverageEnable", "alphaTestEnable", "alphaFunc", "alphaRef",
                   "stencilEnable", "twoSidedStencilMode", "stencilRef", "stencilMask", "stencilWriteMask",
                   "stencilFront", "stencilBack", "srgbWriteEnable", "multisampleEnable", "antialiasedLineEnable", "targets"},
                  "a render state");
        enumField(node, "cullMode", rs.cullMode);
        enumField(node, "fillMode", rs.fillMode);
        boolField(node, "zEnable", rs.zEnable);
        boolField(node, "zWriteEnable", rs.zWriteEnable);
        enumField(node, "zFunc", rs.zFunc);
        floatField(node, "depthBias", rs.depthBias);
        floatField(node, "slopeScaleDepthBias", rs.slopeScaleDepthBias);
        boolField(node, "depthClipEnable", rs.depthClipEnable);
        boolField(node, "scissorTestEnable", rs.scissorTestEnable);
        boolField(node, "alphaBlendEnable", rs.alphaBlendEnable);
        boolField(node, "separateAlphaBlendEnable", rs.separateAlphaBlendEnable);
        enumField(node, "srcBlend", rs.srcBlend);
        enumField(node, "destBlend", rs.destBlend);
        enumField(node, "srcBlendAlpha", rs.srcBlendAlpha);
        enumField(node, "destBlendAlpha", rs.destBlendAlpha);
        enumField(node, "blendOp", rs.blendOp);
        enumField(node, "blendOpAlpha", rs.blendOpAlpha);
        colorField(node, "blendFactor", rs.blendFactor);
        uintField(node, "colorWriteMask", rs.colorWriteMask, 15);
        boolField(node, "alphaToCoverageEnable", rs.alphaToCoverageEnable);
        boolField(node, "alphaTestEnable", rs.alphaTestEnable);
        enumField(node, "alphaFunc", rs.alphaFunc);
        floatField(node, "alphaRef", rs.alphaRef);
        boolField(node, "stencilEnable", rs.stencilEnable);
        boolField(node, "twoSidedStencilMode", rs.twoSidedStencilMode);
        uintField(node, "stencilRef", rs.stencilRef, UINT32_MAX);
        uintField(node, "stencilMask", rs.stencilMask, UINT32_MAX);
        uintField(node, "stencilWriteMask", rs.stencilWriteMask, UINT32_MAX);
        readStencilFace(node, "stencilFront", rs.stencilFront);
        readStencilFace(node, "stencilBack", rs.stencilBack);
        boolField(node, "srgbWriteEnable", rs.srgbWriteEnable);
        boolField(node, "multisampleEnable", rs.multisampleEnable);
        boolField(node, "antialiasedLineEnable", rs.antialiasedLineEnable);
        readTargetStates(node, rs);
    }

    // "targets": {"1": {"blendEnable": false, "colorWriteMask": 15}, ...}: render targets 1..7.
    void readTargetStates(const Node& node, RenderState& rs) {
        const auto* m = node.find("targets");
        if (!m || !expectKind(m->value, Kind::Object, "\"targets\"")) return;
        for (const auto& target : m->value.members) {
            const bool valid = target.key.size() == 1 && target.key[0] >= '1' && target.key[0] <= '7';
            if (!valid) {
                error(target.keyPosition, fmt::format("render target \"{}\" in \"targets\" is not 1..7", target.key));
                continue;
            }
            if (!expectKind(target.value, Kind::Object, "a render target's states")) continue;
            checkKeys(target.value, {"blendEnable", "colorWriteMask"}, "a render target's states");
            const size_t i = size_t(target.key[0] - '1');
            boolField(target.value, "blendEnable", rs.targetBlendEnable[i]);
            uintField(target.value, "colorWriteMask", rs.targetColorWriteMask[i], 15);
        }
    }

    std::optional<TargetBinding> readTargetBinding(const Node& node, const EffectDesc& effect, bool depth) {
        TargetBinding b;
        const Node* textureNode = &node;
        const Node* layerNode = nullptr;
        if (node.kind == Kind::Object) {
            checkKeys(node, {"texture", "layer"}, "a render target binding");
            const auto* t = node.find("texture");
            if (!t) {
                error(node.position, "a render target binding needs a \"texture\"");
                return std::nullopt;
            }
            textureNode = &t->value;
            if (const auto* l = node.find("layer")) layerNode = &l->value;
        } else if (node.kind != Kind::String) {
            error(node.position, fmt::format("a render target binding must be a texture name or "
                                             "{{\"texture\": name, \"layer\": n}}, not {}",
                                             json::toString(node.kind)));
            return std::nullopt;
        }
        b.texture = resolveTexture(*textureNode, effect, depth ? "the depth target" : "a colour target");
        if (b.texture == kNoIndex) return std::nullopt;
        const TextureDesc& texture = effect.textures[b.texture];
        RenderTargetKind wanted = depth ? RenderTargetKind::DepthStencil : RenderTargetKind::Color;
        if (!texture.renderTarget || texture.renderTarget->kind != wanted) {
            error(textureNode->position, fmt::format("texture \"{}\" is not a {} render target (give it a \"renderTarget\" "
                                                     "with a {} format)",
                                                     texture.name, depth ? "depth" : "colour",
                                                     depth ? "depth" : "colour"));
            return std::nullopt;
        }
        if (layerNode) {
            auto layer = readInteger(*layerNode, "\"layer\"", -1, int64_t(texture.renderTarget->layers) - 1);
            if (!layer) return std::nullopt;
            b.layer = static_cast<int32_t>(*layer);
        }
        return b;
    }

    std::optional<PassTargets> readTargets(const Node& node, const EffectDesc& effect) {
        if (!expectKind(node, Kind::Object, "\"targets\"")) return std::nullopt;
        checkKeys(node, {"color", "depth", "clearColor", "clearDepth", "clearStencil", "keepCurrentTargets"}, "pass targets");
        PassTargets t;
        if (const Node* list = arrayField(node, "color", 8, "colour targets"))
            for (const auto& item : list->items)
                if (auto b = readTargetBinding(item, effect, false)) t.colorTargets.push_back(*b);
        if (const auto* m = node.find("depth")) t.depthTarget = readTargetBinding(m->value, effect, true);
        colorField(node, "clearColor", t.clearColor);
        floatField(node, "clearDepth", t.clearDepth);
        uintField(node, "clearStencil", t.clearStencil, UINT32_MAX);
        std::optional<bool> keep;
        boolField(node, "keepCurrentTargets", keep);
        t.keepCurrentTargets = keep.value_or(false);
        return t;
    }

    // --- HLSL ------------------------------------------------------------------------

    std::string lineDirective(uint32_t line, const std::string& file) const {
        if (file.empty()) return fmt::format("#line {}\n", line);
        return fmt::format("#line {} \"{}\"\n", line, file);
    }

    // Inline code maps back to the JSON: before each line whose JSON line is not the one
    // glslang would count next, a #line directive; leading spaces put the code at the
    // column where it stands in the JSON file (exact unless the string holds escapes).
    void appendInlineLine(std::string& out, uint32_t& nextLine, const Node& element) {
        uint32_t line = element.position.line;
        std::string_view rest = element.text;
        for (;;) {
            auto newline = rest.find('\n');
            std::string_view piece = rest.substr(0, newline);
            if (!piece.empty() && piece.back() == '\r') piece.remove_suffix(1);
            if (nextLine != line) out += lineDirective(line, m_path);
            if (!piece.empty()) out.append(element.position.column, ' ');
            out += piece;
            out += '\n';
            nextLine = line + 1;
            if (newline == std::string_view::npos) break;
            rest = rest.substr(newline + 1);
        }
    }

    // The code goes through the same preprocessor as .fx code (#include, #define, #if,
    // LoadOptions::defines), so EffectDesc::hlsl.text honours the preprocessed-HLSL contract
    // whichever form the effect came in; Wave follows the #line directives written for
    // inline code, so its messages and the final text point into the JSON file.
    void readHlsl(const Node& node, HlslSource& hlsl) {
        std::string raw, rawPath = m_path;
        if (!readRawHlsl(node, raw, rawPath)) return;
        Diagnostics preprocessing;
        PreprocessedSource source = preprocess(raw, rawPath, m_options, preprocessing);
        m_diagnostics.append(preprocessing);
        if (preprocessing.hasErrors()) {
            m_failed = true;
            return;
        }
        hlsl.text = writeHlsl(source);
        hlsl.files.clear();
        if (!m_path.empty() && rawPath != m_path) hlsl.files.push_back(m_path);
        for (const auto& f : source.files)
            if (std::find(hlsl.files.begin(), hlsl.files.end(), f) == hlsl.files.end()) hlsl.files.push_back(f);
    }

    // The code as written: inline lines with #line directives, or the file's contents
    // (then `path` becomes the file's, so its own #includes resolve next to it).
    bool readRawHlsl(const Node& node, std::string& text, std::string& path) {
        uint32_t nextLine = 0;
        switch (node.kind) {
            case Kind::String: appendInlineLine(text, nextLine, node); return true;
            case Kind::Array:
                for (const auto& item : node.items) {
                    if (!expectKind(item, Kind::String, "a line of \"hlsl\"")) continue;
                    appendInlineLine(text, nextLine, item);
                    if (text.size() > m_limits.maxFileBytes) {
                        error(item.position, fmt::format("inline HLSL is over the limit of {} bytes", m_limits.maxFileBytes));
                        return false;
                    }
                }
                return !m_failed;
            case Kind::Object: {
                checkKeys(node, {"file"}, "\"hlsl\"");
                const auto* m = node.find("file");
                if (!m) {
                    error(node.position, "\"hlsl\" as an object needs a \"file\" (relative to the JSON file)");
                    return false;
                }
                auto file = readString(m->value, "\"file\"");
                if (!file) return false;
                auto resolved = resolveCodeFile(*file, m->value.position);
                if (!resolved) return false;
                auto contents = m_fileSystem->readFile(*resolved);
                if (!contents) {
                    error(m->value.position, fmt::format("cannot read HLSL file \"{}\"", *resolved));
                    return false;
                }
                if (contents->size() > m_limits.maxFileBytes) {
                    error(m->value.position, fmt::format("HLSL file \"{}\" is {} bytes, over the limit of {}", *resolved,
                                                         contents->size(), m_limits.maxFileBytes));
                    return false;
                }
                text = std::move(*contents);
                path = *resolved;
                return true;
            }
            default:
                error(node.position, fmt::format("\"hlsl\" must be a string, an array of lines or {{\"file\": path}}, not {}",
                                                 json::toString(node.kind)));
                return false;
        }
    }

    // The sandbox of LoadOptions: a relative path inside the JSON file's folder or an
    // include folder; absolute paths and `..` escapes only with allowPathsOutside.
    std::optional<std::string> resolveCodeFile(const std::string& file, json::Position where) {
        namespace fs = std::filesystem;
        fs::path requested(file);
        if (file.empty()) {
            error(where, "\"file\" is empty");
            return std::nullopt;
        }
        if (requested.is_absolute()) {
            if (!m_options.allowPathsOutside) {
                error(where, fmt::format("absolute path \"{}\" is not allowed (only paths relative to the effect; "
                                         "LoadOptions::allowPathsOutside permits it)",
                                         file));
                return std::nullopt;
            }
            if (m_fileSystem->exists(file)) return file;
            error(where, fmt::format("cannot find HLSL file \"{}\"", file));
            return std::nullopt;
        }
        std::vector<fs::path> dirs;
        dirs.push_back(fs::path(m_path).parent_path());
        for (const auto& d : m_options.includeDirs) dirs.emplace_back(d);
        const PathSandbox sandbox(m_path, m_options.root, m_options.includeDirs, m_options.allowPathsOutside);
        bool escaped = false;
        for (const auto& dir : dirs) {
            const std::string full = (dir / requested).lexically_normal().string();
            if (!m_fileSystem->exists(full)) continue;
            // Resolves symlinks: a link inside the folder that points outside is an escape.
            if (!sandbox.allows(full)) {
                escaped = true;
                continue;
            }
            return full;
        }
        if (escaped)
            error(where, fmt::format("\"{}\" is outside the sandbox root ({}) and the include folders "
                                     "(LoadOptions::allowPathsOutside permits it)", file, sandbox.root()));
        else
            error(where, fmt::format("cannot find HLSL file \"{}\" next to the effect or in the include folders", file));
        return std::nullopt;
    }

    std::string m_path;
    const LoadOptions& m_options;
    LoadLimits m_limits;
    Diagnostics& m_diagnostics;
    DiskFileSystem m_disk;
    FileSystem* m_fileSystem = nullptr;
    bool m_failed = false;
};

// ---------------------------------------------------------------------------------------
// Writer: a tiny output tree so numbers keep their exact spelling (floats as floats,
// doubles as doubles) and short arrays stay on one line.

struct OutMember;

struct Out {
    enum class K { Raw, Array, Object } k = K::Raw;
    std::string raw;  // a scalar's JSON text
    std::vector<Out> items;
    std::vector<OutMember> members;
    bool multiline = false;  // force one element per line (HLSL lines)

    static Out object();
    static Out array();
    void add(std::string key, Out value);
    void push(Out value);
};

struct OutMember {
    std::string first;  // key
    Out second;         // value
};

Out Out::object() {
    Out o;
    o.k = K::Object;
    return o;
}
Out Out::array() {
    Out o;
    o.k = K::Array;
    return o;
}
void Out::push(Out value) { items.push_back(std::move(value)); }
void Out::add(std::string key, Out value) { members.push_back({std::move(key), std::move(value)}); }

std::string quote(std::string_view s) {
    // Invalid UTF-8 (Latin-1 comments in old effects) becomes U+FFFD rather than failing.
    return nlohmann::json(std::string(s)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

Out str(std::string_view s) { Out o; o.raw = quote(s); return o; }
Out boolean(bool b) { Out o; o.raw = b ? "true" : "false"; return o; }
Out integer(int64_t v) { Out o; o.raw = fmt::format("{}", v); return o; }

template <class T> std::string shortest(T v) {
    char buffer[64];
    auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    std::string s(buffer, end);
    if (s.find_first_of(".eE") == std::string::npos) s += ".0";
    return s;
}

// Whole numbers print as integers (so an int default reads "3", not "3.0"); the rest in
// the shortest form that reads back to the same bits.
template <class T> Out number(T v) {
    Out o;
    if (std::isnan(v)) o.raw = "\"nan\"";
    else if (std::isinf(v)) o.raw = v > 0 ? "\"inf\"" : "\"-inf\"";
    else if (v == std::floor(v) && std::fabs(v) < 9007199254740992.0 && !(v == 0 && std::signbit(v)))
        o.raw = fmt::format("{}", static_cast<int64_t>(v));
    else o.raw = shortest(v);
    return o;
}

Out color(const std::array<float, 4>& c) {
    Out a = Out::array();
    for (float f : c) a.push(number(f));
    return a;
}

// The one-line form of a value, when it has one: scalars, and arrays/objects of them
// (nested objects too), but never a matrix (rows read better one per line) or HLSL.
std::optional<std::string> inlineForm(const Out& o, size_t budget) {
    std::string s;
    switch (o.k) {
        case Out::K::Raw: s = o.raw; break;
        case Out::K::Array:
            if (o.multiline) return std::nullopt;
            s = "[";
            for (size_t i = 0; i < o.items.size(); ++i) {
                if (o.items[i].k == Out::K::Array) return std::nullopt;
                auto item = inlineForm(o.items[i], budget);
                if (!item) return std::nullopt;
                s += (i ? ", " : "") + *item;
                if (s.size() > budget) return std::nullopt;
            }
            s += "]";
            break;
        case Out::K::Object:
            s = "{";
            for (size_t i = 0; i < o.members.size(); ++i) {
                auto value = inlineForm(o.members[i].second, budget);
                if (!value) return std::nullopt;
                s += (i ? ", " : "") + quote(o.members[i].first) + ": " + *value;
                if (s.size() > budget) return std::nullopt;
            }
            s += "}";
            break;
    }
    if (s.size() > budget) return std::nullopt;
    return s;
}

constexpr size_t kLineWidth = 100;

void print(const Out& o, size_t indent, size_t used, std::string& out) {
    if (o.k == Out::K::Raw) {
        out += o.raw;  // a scalar has no other form, however long
        return;
    }
    size_t budget = kLineWidth > indent + used ? kLineWidth - indent - used : 0;
    if (auto line = inlineForm(o, budget)) {
        out += *line;
        return;
    }
    if (o.k == Out::K::Array) {
        out += "[\n";
        for (size_t i = 0; i < o.items.size(); ++i) {
            out.append(indent + 2, ' ');
            print(o.items[i], indent + 2, 0, out);
            out += i + 1 < o.items.size() ? ",\n" : "\n";
        }
        out.append(indent, ' ');
        out += ']';
        return;
    }
    out += "{\n";
    for (size_t i = 0; i < o.members.size(); ++i) {
        out.append(indent + 2, ' ');
        std::string key = quote(o.members[i].first) + ": ";
        out += key;
        print(o.members[i].second, indent + 2, key.size(), out);
        out += i + 1 < o.members.size() ? ",\n" : "\n";
    }
    out.append(indent, ' ');
    out += '}';
}

Out numbersArray(const std::vector<double>& numbers, bool asBool) {
    Out a = Out::array();
    for (double d : numbers) a.push(asBool ? boolean(d != 0) : number(d));
    return a;
}

Out writeValue(const Value& v) {
    const ValueType& t = v.type;
    if (t.base == BaseType::String && v.numbers.empty()) return str(v.text);
    if (!t.isNumeric() && t.base != BaseType::String && v.numbers.empty() && !v.text.empty()) return str(v.text);
    if (v.text.empty() && t.base != BaseType::String) {
        bool asBool = t.base == BaseType::Bool &&
                      std::all_of(v.numbers.begin(), v.numbers.end(), [](double d) { return d == 0 || d == 1; });
        if (t.isNumeric() && v.numbers.size() == 1 && t.componentCount() == 1)
            return asBool ? boolean(v.numbers[0] != 0) : number(v.numbers[0]);
        if (t.isMatrix() && t.arraySize == 0 && v.numbers.size() == t.componentCount()) {
            Out rows = Out::array();
            for (size_t r = 0; r < t.rows; ++r) {
                std::vector<double> row(v.numbers.begin() + r * t.columns, v.numbers.begin() + (r + 1) * t.columns);
                rows.push(numbersArray(row, asBool));
            }
            return rows;
        }
        return numbersArray(v.numbers, asBool);
    }
    Out general = Out::object();
    general.add("numbers", numbersArray(v.numbers, false));
    general.add("text", str(v.text));
    return general;
}

void writeAnnotations(Out& owner, const std::vector<Annotation>& annotations) {
    if (annotations.empty()) return;
    Out list = Out::array();
    for (const auto& a : annotations) {
        Out o = Out::object();
        o.add("name", str(a.name));
        o.add("type", str(typeSpelling(a.value.type)));
        o.add("value", writeValue(a.value));
        list.push(std::move(o));
    }
    owner.add("annotations", std::move(list));
}

template <class E> void putEnum(Out& o, std::string_view key, const std::optional<E>& v) {
    if (v) o.add(std::string(key), str(toString(*v)));
}
void putBool(Out& o, std::string_view key, const std::optional<bool>& v) {
    if (v) o.add(std::string(key), boolean(*v));
}
void putFloat(Out& o, std::string_view key, const std::optional<float>& v) {
    if (v) o.add(std::string(key), number(*v));
}
template <class T> void putUInt(Out& o, std::string_view key, const std::optional<T>& v) {
    if (v) o.add(std::string(key), integer(static_cast<int64_t>(*v)));
}
void putColor(Out& o, std::string_view key, const std::optional<std::array<float, 4>>& v) {
    if (v) o.add(std::string(key), color(*v));
}

Out writeParameter(const ParameterDesc& p) {
    Out o = Out::object();
    o.add("name", str(p.name));
    o.add("type", str(typeSpelling(p.type)));
    if (!p.semantic.empty()) o.add("semantic", str(p.semantic));
    if (p.shared) o.add("shared", boolean(true));
    if (!p.constantBuffer.empty()) o.add("constantBuffer", str(p.constantBuffer));
    writeAnnotations(o, p.annotations);
    if (p.defaultValue) o.add("default", writeValue(*p.defaultValue));
    return o;
}

Out writeTexture(const TextureDesc& t) {
    Out o = Out::object();
    o.add("name", str(t.name));
    if (t.kind != TextureKind::Unspecified) o.add("kind", str(toString(t.kind)));
    if (!t.semantic.empty()) o.add("semantic", str(t.semantic));
    if (!t.resourceFile.empty()) o.add("file", str(t.resourceFile));
    if (t.renderTarget) {
        const auto& rt = *t.renderTarget;
        Out r = Out::object();
        bool inferred = (rt.kind == RenderTargetKind::DepthStencil) == isDepthFormat(rt.format);
        if (!inferred) r.add("kind", str(toString(rt.kind)));
        r.add("format", str(toString(rt.format)));
        if (rt.width || rt.height) {
            Out size = Out::array();
            size.push(integer(rt.width));
            size.push(integer(rt.height));
            r.add("size", std::move(size));
        }
        if (rt.sizeFromViewport) {
            Out ratio = Out::array();
            ratio.push(number(rt.viewportRatio[0]));
            ratio.push(number(rt.viewportRatio[1]));
            r.add("viewportRatio", std::move(ratio));
        }
        if (rt.layers != 1) r.add("layers", integer(rt.layers));
        if (rt.mipLevels != 1) r.add("mipLevels", integer(rt.mipLevels));
        o.add("renderTarget", std::move(r));
    }
    writeAnnotations(o, t.annotations);
    return o;
}

std::string_view textureName(const EffectDesc& effect, uint32_t index) {
    return index < effect.textures.size() ? std::string_view(effect.textures[index].name) : std::string_view("?");
}

Out writeSampler(const EffectDesc& effect, const SamplerDesc& s) {
    Out o = Out::object();
    o.add("name", str(s.name));
    if (s.kind != TextureKind::Unspecified) o.add("kind", str(toString(s.kind)));
    if (s.d3d10SamplerState) o.add("d3d10SamplerState", boolean(true));
    if (s.texture != kNoIndex) o.add("texture", str(textureName(effect, s.texture)));
    putEnum(o, "minFilter", s.minFilter);
    putEnum(o, "magFilter", s.magFilter);
    putEnum(o, "mipFilter", s.mipFilter);
    putEnum(o, "addressU", s.addressU);
    putEnum(o, "addressV", s.addressV);
    putEnum(o, "addressW", s.addressW);
    putColor(o, "borderColor", s.borderColor);
    putUInt(o, "maxAnisotropy", s.maxAnisotropy);
    putFloat(o, "mipLodBias", s.mipLodBias);
    putUInt(o, "maxMipLevel", s.maxMipLevel);
    putEnum(o, "comparisonFunc", s.comparisonFunc);
    putFloat(o, "minLod", s.minLod);
    putFloat(o, "maxLod", s.maxLod);
    putBool(o, "srgbTexture", s.srgbTexture);
    writeAnnotations(o, s.annotations);
    return o;
}

Out writeStencilFace(const StencilFace& f) {
    Out o = Out::object();
    putEnum(o, "func", f.func);
    putEnum(o, "fail", f.fail);
    putEnum(o, "depthFail", f.depthFail);
    putEnum(o, "pass", f.pass);
    return o;
}

Out writeRenderState(const RenderState& rs) {
    Out o = Out::object();
    putEnum(o, "cullMode", rs.cullMode);
    putEnum(o, "fillMode", rs.fillMode);
    putBool(o, "zEnable", rs.zEnable);
    putBool(o, "zWriteEnable", rs.zWriteEnable);
    putEnum(o, "zFunc", rs.zFunc);
    putFloat(o, "depthBias", rs.depthBias);
    putFloat(o, "slopeScaleDepthBias", rs.slopeScaleDepthBias);
    putBool(o, "depthClipEnable", rs.depthClipEnable);
    putBool(o, "scissorTestEnable", rs.scissorTestEnable);
    putBool(o, "alphaBlendEnable", rs.alphaBlendEnable);
    putBool(o, "separateAlphaBlendEnable", rs.separateAlphaBlendEnable);
    putEnum(o, "srcBlend", rs.srcBlend);
    putEnum(o, "destBlend", rs.destBlend);
    putEnum(o, "srcBlendAlpha", rs.srcBlendAlpha);
    putEnum(o, "destBlendAlpha", rs.destBlendAlpha);
    putEnum(o, "blendOp", rs.blendOp);
    putEnum(o, "blendOpAlpha", rs.blendOpAlpha);
    putColor(o, "blendFactor", rs.blendFactor);
    putUInt(o, "colorWriteMask", rs.colorWriteMask);
    putBool(o, "alphaToCoverageEnable", rs.alphaToCoverageEnable);
    putBool(o, "alphaTestEnable", rs.alphaTestEnable);
    putEnum(o, "alphaFunc", rs.alphaFunc);
    putFloat(o, "alphaRef", rs.alphaRef);
    putBool(o, "stencilEnable", rs.stencilEnable);
    putBool(o, "twoSidedStencilMode", rs.twoSidedStencilMode);
    putUInt(o, "stencilRef", rs.stencilRef);
    putUInt(o, "stencilMask", rs.stencilMask);
    putUInt(o, "stencilWriteMask", rs.stencilWriteMask);
    Out front = writeStencilFace(rs.stencilFront);
    if (!front.members.empty()) o.add("stencilFront", std::move(front));
    Out back = writeStencilFace(rs.stencilBack);
    if (!back.members.empty()) o.add("stencilBack", std::move(back));
    putBool(o, "srgbWriteEnable", rs.srgbWriteEnable);
    putBool(o, "multisampleEnable", rs.multisampleEnable);
    putBool(o, "antialiasedLineEnable", rs.antialiasedLineEnable);
    Out targets = Out::object();
    for (size_t i = 0; i < rs.targetBlendEnable.size(); ++i) {
        Out target = Out::object();
        putBool(target, "blendEnable", rs.targetBlendEnable[i]);
        putUInt(target, "colorWriteMask", rs.targetColorWriteMask[i]);
        if (!target.members.empty()) targets.add(std::to_string(i + 1), std::move(target));
    }
    if (!targets.members.empty()) o.add("targets", std::move(targets));
    return o;
}

Out writeBinding(const EffectDesc& effect, const TargetBinding& b) {
    if (b.layer == -1) return str(textureName(effect, b.texture));
    Out o = Out::object();
    o.add("texture", str(textureName(effect, b.texture)));
    o.add("layer", integer(b.layer));
    return o;
}

Out writePass(const EffectDesc& effect, const PassDesc& p) {
    Out o = Out::object();
    o.add("name", str(p.name));
    writeAnnotations(o, p.annotations);
    if (!p.shaders.empty()) {
        Out shaders = Out::object();
        for (const auto& s : p.shaders) {
            bool bareNull = s.kind == ShaderSourceKind::Null && s.entryPoint.empty() && s.profile.empty() &&
                            s.uniformArguments.empty();
            if (bareNull) {
                Out null;
                null.raw = "null";
                shaders.add(std::string(toString(s.stage)), std::move(null));
                continue;
            }
            Out so = Out::object();
            if (s.kind != ShaderSourceKind::Hlsl) so.add("kind", str(toString(s.kind)));
            so.add("entry", str(s.entryPoint));
            if (!s.profile.empty()) so.add("profile", str(s.profile));
            if (!s.uniformArguments.empty()) {
                Out args = Out::array();
                for (const auto& a : s.uniformArguments) args.push(str(a));
                so.add("args", std::move(args));
            }
            shaders.add(std::string(toString(s.stage)), std::move(so));
        }
        o.add("shaders", std::move(shaders));
    }
    Out rs = writeRenderState(p.renderState);
    if (!rs.members.empty()) o.add("renderState", std::move(rs));
    if (p.targets) {
        const auto& t = *p.targets;
        Out to = Out::object();
        if (!t.colorTargets.empty()) {
            Out color = Out::array();
            for (const auto& b : t.colorTargets) color.push(writeBinding(effect, b));
            to.add("color", std::move(color));
        }
        if (t.depthTarget) to.add("depth", writeBinding(effect, *t.depthTarget));
        putColor(to, "clearColor", t.clearColor);
        putFloat(to, "clearDepth", t.clearDepth);
        putUInt(to, "clearStencil", t.clearStencil);
        if (t.keepCurrentTargets) to.add("keepCurrentTargets", boolean(true));
        o.add("targets", std::move(to));
    }
    if (!p.unsupported.empty()) {
        Out list = Out::array();
        list.multiline = true;
        for (const auto& u : p.unsupported) list.push(str(u.reason));
        o.add("unsupported", std::move(list));
    }
    return o;
}

// ---------------------------------------------------------------------------------------
// HLSL cleanup for the JSON form: the model's text is the parser's output (effect syntax
// blanked to spaces, #line directives); in the JSON it becomes the author's own code, so
// directives go, blank runs collapse and the spaces left by removed syntax close up.

bool isLineDirective(std::string_view line) {
    size_t i = line.find_first_not_of(" \t");
    if (i == std::string_view::npos || line[i] != '#') return false;
    i = line.find_first_not_of(" \t", i + 1);
    if (i == std::string_view::npos || line.substr(i, 4) != "line") return false;
    return i + 4 == line.size() || line[i + 4] == ' ' || line[i + 4] == '\t';
}

struct CleanLine {
    std::string text;
    bool joinable = false;  // ends in code: a following lone ";" may be appended
};

class HlslCleaner {
public:
    std::vector<std::string> run(std::string_view text) {
        std::vector<CleanLine> lines;
        size_t start = 0;
        while (start <= text.size()) {
            size_t end = text.find('\n', start);
            std::string_view line = text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
            if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
            if (!(m_inBlockComment == false && isLineDirective(line))) {
                CleanLine c = clean(line);
                bool lone = c.text.find_first_not_of(" \t") != std::string::npos &&
                            c.text.substr(c.text.find_first_not_of(" \t")) == ";";
                if (lone) {
                    // Join the ";" that ended a declaration whose initializer/annotation
                    // was removed back onto that declaration.
                    size_t k = lines.size();
                    while (k > 0 && lines[k - 1].text.empty()) --k;
                    if (k > 0 && lines[k - 1].joinable) {
                        lines.resize(k);
                        lines.back().text += ';';
                    } else {
                        lines.push_back(std::move(c));
                    }
                } else {
                    lines.push_back(std::move(c));
                }
            }
            if (end == std::string_view::npos) break;
            start = end + 1;
        }
        // Dedent by the common leading spaces (a JSON loader pads inline code to its column).
        size_t common = SIZE_MAX;
        for (const auto& l : lines)
            if (!l.text.empty()) common = std::min(common, l.text.find_first_not_of(' '));
        std::vector<std::string> out;
        for (auto& l : lines) {
            if (l.text.empty() && (out.empty() || out.back().empty())) continue;
            out.push_back(l.text.empty() ? std::string() : l.text.substr(common));
        }
        while (!out.empty() && out.back().empty()) out.pop_back();
        return out;
    }

private:
    CleanLine clean(std::string_view line) {
        CleanLine c;
        std::string& s = c.text;
        size_t i = 0;
        bool directive = false;
        if (!m_inBlockComment) {
            size_t indent = line.find_first_not_of(" \t");
            if (indent == std::string_view::npos) return c;  // blank
            s.append(line.substr(0, indent));
            i = indent;
            directive = line[i] == '#';
        }
        bool lineComment = false;
        while (i < line.size()) {
            char ch = line[i];
            if (m_inBlockComment) {
                s += ch;
                if (ch == '*' && i + 1 < line.size() && line[i + 1] == '/') {
                    s += '/';
                    i += 2;
                    m_inBlockComment = false;
                    continue;
                }
                ++i;
                continue;
            }
            if (ch == '/' && i + 1 < line.size() && line[i + 1] == '/') {
                s.append(line.substr(i));
                lineComment = true;
                break;
            }
            if (ch == '/' && i + 1 < line.size() && line[i + 1] == '*') {
                s += "/*";
                i += 2;
                m_inBlockComment = true;
                continue;
            }
            if (ch == '"' || ch == '\'') {
                size_t j = i + 1;
                while (j < line.size() && line[j] != ch) j += line[j] == '\\' ? 2 : 1;
                j = std::min(j + 1, line.size());
                s.append(line.substr(i, j - i));
                i = j;
                continue;
            }
            if (ch == ' ' || ch == '\t') {
                size_t j = line.find_first_not_of(" \t", i);
                if (j == std::string_view::npos) break;  // trailing
                char next = line[j];
                bool run = j - i > 1 || ch == '\t';
                // Spaces left by removed syntax (or macro layout) before ; , ) ] go; other runs shrink to one.
                if (run && (next == ';' || next == ',' || next == ')' || next == ']')) {
                } else {
                    s.append(run ? std::string_view(" ") : line.substr(i, 1));
                }
                i = j;
                continue;
            }
            s += ch;
            ++i;
        }
        while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.pop_back();
        c.joinable = !lineComment && !m_inBlockComment && !directive && !s.empty() && s.back() != '\\' &&
                     s.find("/*") == std::string::npos;
        return c;
    }

    bool m_inBlockComment = false;
};

}  // namespace

LoadResult parseJsonEffect(std::string_view text, const std::string& path, const LoadOptions& options) {
    LoadResult result;
    JsonEffectLoader loader(path, options, result.diagnostics);
    result.effect = loader.load(text);
    if (result.effect) {
        // SAS Scripts travel as annotations in both forms; the JSON states pass targets under
        // "targets" itself, so only what passes draw and technique steps come from Scripts.
        ScriptOptions scripts;
        scripts.passTargets = false;
        resolveSasScripts(*result.effect, scripts, result.diagnostics);
        finishEffect(*result.effect, options, result.diagnostics);
        if (result.diagnostics.hasErrors()) result.effect.reset();
    }
    return result;
}

std::string writeJsonRenderState(const RenderState& state) {
    std::string out;
    print(writeRenderState(state), 0, 0, out);
    return out;
}

std::string writeJsonEffect(const EffectDesc& effect) {
    Out root = Out::object();
    root.add("$schema", str("fxrt-effect.schema.json"));
    if (!effect.defines.empty()) {
        Out defines = Out::array();
        for (const auto& d : effect.defines) defines.push(str(d));
        root.add("defines", std::move(defines));
    }
    writeAnnotations(root, effect.annotations);
    if (!effect.parameters.empty()) {
        Out list = Out::array();
        for (const auto& p : effect.parameters) list.push(writeParameter(p));
        root.add("parameters", std::move(list));
    }
    if (!effect.textures.empty()) {
        Out list = Out::array();
        for (const auto& t : effect.textures) list.push(writeTexture(t));
        root.add("textures", std::move(list));
    }
    if (!effect.samplers.empty()) {
        Out list = Out::array();
        for (const auto& s : effect.samplers) list.push(writeSampler(effect, s));
        root.add("samplers", std::move(list));
    }
    if (!effect.techniques.empty()) {
        Out list = Out::array();
        for (const auto& t : effect.techniques) {
            Out o = Out::object();
            o.add("name", str(t.name));
            if (t.syntax != TechniqueSyntax::D3D9) o.add("syntax", str(toString(t.syntax)));
            writeAnnotations(o, t.annotations);
            Out passes = Out::array();
            for (const auto& p : t.passes) passes.push(writePass(effect, p));
            o.add("passes", std::move(passes));
            list.push(std::move(o));
        }
        root.add("techniques", std::move(list));
    }
    auto lines = HlslCleaner().run(effect.hlsl.text);
    if (!lines.empty()) {
        Out code = Out::array();
        code.multiline = true;
        for (const auto& l : lines) code.push(str(l));
        root.add("hlsl", std::move(code));
    }
    std::string out;
    print(root, 0, 0, out);
    out += '\n';
    return out;
}

}  // namespace fxrt
