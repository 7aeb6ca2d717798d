#include "samples/browser/sample_definition.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

namespace fxrt::samples {

namespace {

using Json = nlohmann::json;

// nlohmann::json keeps no positions, so a key's diagnostic points at its first
// occurrence in the text (good enough for hand-written sample files).
class Reader {
public:
    Reader(const std::string& text, const std::string& path, Diagnostics& d) : m_text(text), m_path(path), m_d(d) {}

    SourceLocation at(const std::string& key) const {
        size_t pos = key.empty() ? std::string::npos : m_text.find("\"" + key + "\"");
        return offsetLocation(pos == std::string::npos ? 0 : pos);
    }
    SourceLocation offsetLocation(size_t offset) const {
        SourceLocation loc{m_path, 1, 1};
        for (size_t i = 0; i < offset && i < m_text.size(); ++i) {
            if (m_text[i] == '\n') {
                ++loc.line;
                loc.column = 1;
            } else {
                ++loc.column;
            }
        }
        return loc;
    }
    void error(const std::string& key, const std::string& message) { m_d.error(at(key), message); }

    void checkKeys(const Json& object, const std::string& where, std::initializer_list<const char*> allowed) {
        std::vector<std::string_view> names(allowed.begin(), allowed.end());
        for (auto it = object.begin(); it != object.end(); ++it) {
            if (std::find(names.begin(), names.end(), it.key()) != names.end()) continue;
            std::string hint = closestMatch(it.key(), names);
            error(it.key(), "unknown key \"" + it.key() + "\" in " + where +
                                (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)"));
        }
    }

    std::string string(const Json& object, const char* key, std::string fallback = {}) {
        if (!object.contains(key)) return fallback;
        if (!object[key].is_string()) {
            error(key, std::string("\"") + key + "\" must be a string");
            return fallback;
        }
        return object[key].get<std::string>();
    }
    float number(const Json& object, const char* key, float fallback) {
        if (!object.contains(key)) return fallback;
        if (!object[key].is_number()) {
            error(key, std::string("\"") + key + "\" must be a number");
            return fallback;
        }
        return object[key].get<float>();
    }
    std::vector<float> numbers(const Json& value, const std::string& key) {
        std::vector<float> out;
        if (value.is_number()) return {value.get<float>()};
        if (value.is_boolean()) return {value.get<bool>() ? 1.0f : 0.0f};
        if (!value.is_array()) {
            error(key, "\"" + key + "\" must be a number, a bool or an array of numbers");
            return out;
        }
        for (const Json& v : value) {
            if (!v.is_number()) {
                error(key, "\"" + key + "\" must contain only numbers");
                return {};
            }
            out.push_back(v.get<float>());
        }
        return out;
    }
    std::vector<std::string> strings(const Json& object, const char* key) {
        std::vector<std::string> out;
        if (!object.contains(key)) return out;
        const Json& v = object[key];
        if (!v.is_array()) {
            error(key, std::string("\"") + key + "\" must be an array of strings");
            return out;
        }
        for (const Json& s : v) {
            if (!s.is_string()) {
                error(key, std::string("\"") + key + "\" must contain only strings");
                return {};
            }
            out.push_back(s.get<std::string>());
        }
        return out;
    }

    std::string resolve(const std::string& relative) const {
        std::filesystem::path p(relative);
        if (p.is_relative()) p = std::filesystem::path(m_path).parent_path() / p;
        return p.lexically_normal().string();
    }

private:
    const std::string& m_text;
    const std::string& m_path;
    Diagnostics& m_d;
};

std::string lowerExtension(const std::string& file) {
    std::string ext = std::filesystem::path(file).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

std::optional<SampleEffect> readEffect(Reader& r, const Json& json, const std::string& where, bool mapping) {
    if (!json.is_object()) {
        r.error(where, "\"" + where + "\" must be an object");
        return std::nullopt;
    }
    r.checkKeys(json, where, {"file", "technique", "techniques", "defines", "show"});
    SampleEffect effect;
    std::string file = r.string(json, "file");
    if (file.empty()) {
        r.error(where, "\"" + where + "\" needs a \"file\"");
        return std::nullopt;
    }
    effect.file = r.resolve(file);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(effect.file, ec)) {
        r.error("file", "effect file not found: " + effect.file);
        return std::nullopt;
    }
    effect.technique = r.string(json, "technique");
    effect.defines = r.strings(json, "defines");
    effect.showTargets = r.strings(json, "show");
    if (mapping) {
        if (!json.contains("techniques") || !json["techniques"].is_object()) {
            r.error(where, "an environment effect needs \"techniques\": {\"generate\", \"reflector\"}");
            return std::nullopt;
        }
        const Json& t = json["techniques"];
        r.checkKeys(t, "techniques", {"generate", "reflector"});
        effect.techniques.generate = r.string(t, "generate");
        effect.techniques.reflector = r.string(t, "reflector");
        if (effect.techniques.reflector.empty()) r.error("techniques", "\"techniques\" needs a \"reflector\"");
    }
    return effect;
}

}  // namespace

std::string_view toString(EnvironmentMapping mapping) {
    switch (mapping) {
        case EnvironmentMapping::Paraboloid: return "paraboloid";
        case EnvironmentMapping::Cube: return "cube";
        case EnvironmentMapping::Sphere: return "sphere";
    }
    return "?";
}

const SampleEffect* SampleDefinition::currentEffect() const {
    if (scene == SceneKind::Mesh) return effects.empty() ? nullptr : &effects[0];
    const auto& m = mappings[size_t(mapping)];
    return m ? &*m : nullptr;
}

std::vector<std::string> SampleDefinition::techniquesDrawnFrom(const std::string& file, const std::string& pickedTechnique) const {
    std::vector<std::string> names;
    auto add = [&](const std::string& name) {
        if (!name.empty() && std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    };
    const SampleEffect* which = currentEffect();
    if (scene == SceneKind::Mesh) {
        if (which && which->file == file) {
            const std::string& drawn = pickedTechnique.empty() ? which->technique : pickedTechnique;
            if (drawn.empty()) return {};  // the first technique, whichever it is
            add(drawn);
        }
        return names;
    }
    if (which && which->file == file) {
        add(which->techniques.generate);
        add(which->techniques.reflector);
    }
    if (environment && environment->file == file) add(environment->technique);
    return names;
}

SampleResult parseSample(const std::string& text, const std::string& path) {
    SampleResult result;
    Reader r(text, path, result.diagnostics);
    Json json;
    try {
        json = Json::parse(text);
    } catch (const Json::parse_error& e) {
        result.diagnostics.error(r.offsetLocation(e.byte > 0 ? e.byte - 1 : 0), std::string("invalid JSON: ") + e.what());
        return result;
    }
    if (!json.is_object()) {
        result.diagnostics.error({path, 1, 1}, "a sample file must hold a JSON object");
        return result;
    }
    r.checkKeys(json, "the sample", {"name", "description", "scene", "mesh", "effect", "mappings", "mapping",
                                     "objects", "tessellation", "rotateReflector", "camera", "parameters", "environment"});
    SampleDefinition s;
    s.path = path;
    s.name = r.string(json, "name", std::filesystem::path(path).stem().string());
    s.description = r.string(json, "description");

    std::string scene = r.string(json, "scene", "mesh");
    if (scene == "mesh") s.scene = SceneKind::Mesh;
    else if (scene == "environment") s.scene = SceneKind::Environment;
    else r.error("scene", "\"scene\" must be \"mesh\" or \"environment\", not \"" + scene + "\"");

    std::string mesh = r.string(json, "mesh", "sphere");
    if (mesh == "sphere") s.mesh = MeshKind::Sphere;
    else if (mesh == "cube") s.mesh = MeshKind::Cube;
    else if (mesh == "plane") s.mesh = MeshKind::Plane;
    else if (const std::string ext = lowerExtension(mesh); ext == ".gltf" || ext == ".glb" || ext == ".obj") {
        s.mesh = MeshKind::File;
        s.meshFile = r.resolve(mesh);
        if (!std::filesystem::is_regular_file(s.meshFile)) r.error("mesh", "mesh file \"" + s.meshFile + "\" not found");
    } else {
        r.error("mesh", "\"mesh\" must be \"sphere\", \"cube\", \"plane\" or a .gltf, .glb or .obj file, not \"" + mesh + "\"");
    }

    if (s.scene == SceneKind::Mesh) {
        if (!json.contains("effect")) r.error("", "a mesh sample needs an \"effect\"");
        else if (auto e = readEffect(r, json["effect"], "effect", false)) s.effects.push_back(*e);
        if (json.contains("mappings")) r.error("mappings", "\"mappings\" is for environment samples");
    } else {
        if (!json.contains("mappings") || !json["mappings"].is_object()) {
            r.error("", "an environment sample needs \"mappings\": {\"paraboloid\": {...}, ...}");
        } else {
            const Json& m = json["mappings"];
            r.checkKeys(m, "mappings", {"paraboloid", "cube", "sphere"});
            for (uint32_t i = 0; i < kMappingCount; ++i) {
                std::string key(toString(EnvironmentMapping(i)));
                if (m.contains(key)) s.mappings[i] = readEffect(r, m[key], key, true);
            }
        }
        std::string mapping = r.string(json, "mapping", "paraboloid");
        bool found = false;
        for (uint32_t i = 0; i < kMappingCount; ++i) {
            if (mapping != toString(EnvironmentMapping(i))) continue;
            s.mapping = EnvironmentMapping(i);
            found = true;
        }
        if (!found) r.error("mapping", "\"mapping\" must be \"paraboloid\", \"cube\" or \"sphere\"");
        else if (!s.mappings[size_t(s.mapping)]) r.error("mapping", "\"mapping\" names a mapping the sample lacks");
        if (json.contains("effect")) r.error("effect", "an environment sample names its effects in \"mappings\"");
        if (!json.contains("environment")) r.error("", "an environment sample needs \"environment\": {\"file\", \"technique\"}");
        else s.environment = readEffect(r, json["environment"], "environment", false);
    }

    s.objectCount = static_cast<uint32_t>(std::clamp(r.number(json, "objects", 200.0f), 0.0f, 2000.0f));
    s.tessellation = static_cast<uint32_t>(std::clamp(r.number(json, "tessellation", 32.0f), 3.0f, 256.0f));
    if (json.contains("rotateReflector")) {
        if (json["rotateReflector"].is_boolean()) s.rotateReflector = json["rotateReflector"].get<bool>();
        else r.error("rotateReflector", "\"rotateReflector\" must be true or false");
    }
    if (json.contains("camera")) {
        const Json& c = json["camera"];
        if (!c.is_object()) {
            r.error("camera", "\"camera\" must be an object");
        } else {
            r.checkKeys(c, "camera", {"target", "distance", "yawDegrees", "pitchDegrees"});
            if (c.contains("target")) {
                std::vector<float> t = r.numbers(c["target"], "target");
                if (t.size() == 3) s.camera.target = {t[0], t[1], t[2]};
                else r.error("target", "\"target\" must be [x, y, z]");
            }
            s.camera.distance = r.number(c, "distance", s.camera.distance);
            s.camera.yaw = glm::radians(r.number(c, "yawDegrees", 0.0f));
            s.camera.pitch = glm::radians(r.number(c, "pitchDegrees", 0.0f));
        }
    }
    if (json.contains("parameters")) {
        const Json& p = json["parameters"];
        if (!p.is_object()) {
            r.error("parameters", "\"parameters\" must be an object of name: value");
        } else {
            for (auto it = p.begin(); it != p.end(); ++it) {
                std::vector<float> values = r.numbers(it.value(), it.key());
                if (!values.empty()) s.parameters.push_back({it.key(), std::move(values)});
            }
        }
    }
    if (!result.diagnostics.hasErrors()) result.sample = std::move(s);
    return result;
}

SampleResult loadSampleFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        SampleResult result;
        result.diagnostics.error({path, 0, 0}, "cannot read the sample file");
        return result;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return parseSample(text.str(), path);
}

std::vector<std::string> listSampleFiles(const std::string& dir) {
    std::vector<std::string> out;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
        if (entry.is_regular_file() && entry.path().extension() == ".json") out.push_back(entry.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace fxrt::samples
