#include "test_manifest.h"

#include "fxrt/core/path_sandbox.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "fxrt/parse/json_document.h"

namespace fxrt::cli {

bool isDefine(const std::string& d) {
    const std::string name = d.substr(0, d.find('='));
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
    for (unsigned char c : name)
        if (!std::isalnum(c) && c != '_') return false;
    return true;
}

void mergeDefine(std::vector<std::string>& defines, const std::string& define) {
    const std::string name = define.substr(0, define.find('='));
    std::erase_if(defines, [&](const std::string& o) { return o.substr(0, o.find('=')) == name; });
    defines.push_back(define);
}

namespace {

namespace fs = std::filesystem;

class ManifestReader {
public:
    ManifestReader(const std::string& path, Diagnostics& d) : m_path(path), m_d(d) {
        const fs::path p(path);
        m_dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
    }

    SourceLocation at(const json::Position& p) const { return {m_path, p.line, p.column}; }
    void error(const json::Position& p, std::string message) { m_d.error(at(p), std::move(message)); }

    std::string resolve(const std::string& relative) const {
        const fs::path p(relative);
        return p.is_absolute() ? relative : (m_dir / p).lexically_normal().string();
    }

    // Reports keys outside `allowed` with a suggestion.
    void checkKeys(const json::Node& object, const std::vector<std::string_view>& allowed, const char* what) {
        for (const auto& m : object.members) {
            if (std::find(allowed.begin(), allowed.end(), m.key) != allowed.end()) continue;
            const std::string best = closestMatch(m.key, allowed);
            error(m.keyPosition, fmt::format("unknown key '{}' in {}{}", m.key, what,
                                             best.empty() ? "" : fmt::format("; did you mean '{}'?", best)));
        }
    }

    bool string(const json::Node& n, const char* what, std::string& out) {
        if (n.kind != json::Kind::String || n.text.empty()) {
            error(n.position, fmt::format("{} must be a non-empty string", what));
            return false;
        }
        out = n.text;
        return true;
    }

    bool number(const json::Node& n, const char* what, double& out) {
        if (n.kind != json::Kind::Number) {
            error(n.position, fmt::format("{} must be a number, not {}", what, json::toString(n.kind)));
            return false;
        }
        out = n.number;
        return true;
    }

    bool vec3(const json::Node& n, const char* what, std::array<float, 3>& out) {
        if (n.kind != json::Kind::Array || n.items.size() != 3) {
            error(n.position, fmt::format("{} must be an array of 3 numbers", what));
            return false;
        }
        for (size_t i = 0; i < 3; ++i) {
            double v = 0;
            if (!number(n.items[i], what, v)) return false;
            out[i] = float(v);
        }
        return true;
    }

    void tolerance(const json::Node& n, CompareTolerance& t) {
        if (n.kind != json::Kind::Object) {
            error(n.position, "\"tolerance\" must be an object");
            return;
        }
        checkKeys(n, {"maxChannelDiff", "maxPixelsOver", "minPsnr"}, "tolerance");
        double v = 0;
        if (const auto* m = n.find("maxChannelDiff"); m && number(m->value, "maxChannelDiff", v)) {
            if (v < 0 || v > 255 || v != std::floor(v))
                error(m->value.position, "maxChannelDiff must be an integer 0..255");
            else
                t.maxChannelDiff = uint32_t(v);
        }
        if (const auto* m = n.find("maxPixelsOver"); m && number(m->value, "maxPixelsOver", v)) {
            if (v < 0 || v > 1)
                error(m->value.position, "maxPixelsOver is a share of pixels, 0..1");
            else
                t.maxPixelsOver = v;
        }
        if (const auto* m = n.find("minPsnr"); m && number(m->value, "minPsnr", v)) {
            if (v < 0)
                error(m->value.position, "minPsnr must be >= 0 (dB)");
            else
                t.minPsnr = v;
        }
    }

    void camera(const json::Node& n, CameraSpec& c) {
        if (n.kind != json::Kind::Object) {
            error(n.position, "\"camera\" must be an object");
            return;
        }
        checkKeys(n, {"eye", "target", "up", "fovY"}, "camera");
        std::array<float, 3> v{};
        if (const auto* m = n.find("eye"); m && vec3(m->value, "eye", v)) c.eye = v;
        if (const auto* m = n.find("target"); m && vec3(m->value, "target", v)) c.target = v;
        if (const auto* m = n.find("up"); m && vec3(m->value, "up", v)) c.up = v;
        double fov = 0;
        if (const auto* m = n.find("fovY"); m && number(m->value, "fovY", fov)) {
            if (fov <= 0 || fov >= 180)
                error(m->value.position, "fovY is in degrees, between 0 and 180");
            else
                c.fovYDegrees = float(fov);
        }
    }

    void parameters(const json::Node& n, std::vector<ParameterSetting>& out) {
        if (n.kind != json::Kind::Object) {
            error(n.position, "\"params\" must be an object of name: value");
            return;
        }
        for (const auto& m : n.members) {
            ParameterSetting s{m.key, {}, at(m.value.position)};
            auto add = [&](const json::Node& v) {
                if (v.kind == json::Kind::Number) {
                    s.values.push_back(v.number);
                    return true;
                }
                if (v.kind == json::Kind::Bool) {
                    s.values.push_back(v.boolean ? 1.0 : 0.0);
                    return true;
                }
                error(v.position, fmt::format("value of parameter '{}' must be numbers or booleans", m.key));
                return false;
            };
            bool ok = true;
            if (m.value.kind == json::Kind::Array) {
                for (const auto& item : m.value.items) ok = add(item) && ok;
                if (m.value.items.empty()) {
                    error(m.value.position, fmt::format("parameter '{}' has an empty value", m.key));
                    ok = false;
                }
            } else {
                ok = add(m.value);
            }
            if (ok) out.push_back(std::move(s));
        }
    }

    // Replaces a texture of the same name (a case's own binding wins over the defaults).
    void textures(const json::Node& n, std::vector<TextureSetting>& out, const PathSandbox& inputs) {
        if (n.kind != json::Kind::Object) {
            error(n.position, "\"textures\" must be an object of name: file");
            return;
        }
        for (const auto& m : n.members) {
            std::string file;
            if (!string(m.value, "a texture file", file)) continue;
            TextureSetting t{m.key, resolve(file), at(m.value.position)};
            if (!inputs.allows(t.path)) {
                error(m.value.position, fmt::format("texture '{}' is outside the sandbox root ({})", t.path, inputs.root()));
                continue;
            }
            std::erase_if(out, [&](const TextureSetting& o) { return o.name == t.name; });
            out.push_back(std::move(t));
        }
    }

    void parametersMerged(const json::Node& n, std::vector<ParameterSetting>& out) {
        std::vector<ParameterSetting> mine;
        parameters(n, mine);
        for (auto& p : mine) {
            std::erase_if(out, [&](const ParameterSetting& o) { return o.name == p.name; });
            out.push_back(std::move(p));
        }
    }

    // "NAME" or "NAME=VALUE", NAME a C identifier; a later define of the same NAME replaces
    // an earlier one (a case's over the defaults', the command line's over both).
    void defines(const json::Node& n, std::vector<std::string>& out) {
        if (n.kind != json::Kind::Array) {
            error(n.position, "\"defines\" must be an array of \"NAME\" or \"NAME=VALUE\" strings");
            return;
        }
        for (const json::Node& item : n.items) {
            std::string d;
            if (!string(item, "a define (\"NAME\" or \"NAME=VALUE\")", d)) continue;
            if (!isDefine(d)) {
                error(item.position, fmt::format("'{}' is not a define: \"NAME\" or \"NAME=VALUE\", NAME a C identifier", d));
                continue;
            }
            mergeDefine(out, d);
        }
    }

    void includeDirs(const json::Node& n, std::vector<std::string>& out, const PathSandbox& inputs) {
        if (n.kind != json::Kind::Array) {
            error(n.position, "\"includeDirs\" must be an array of folders (relative to the manifest)");
            return;
        }
        for (const json::Node& item : n.items) {
            std::string dir;
            if (!string(item, "an include folder", dir)) continue;
            const std::string path = resolve(dir);
            if (!inputs.allows(path)) {
                error(item.position, fmt::format("include folder '{}' is outside the sandbox root ({}); --root DIR moves "
                                                 "it, --allow-outside-paths lifts it", dir, inputs.root()));
                continue;
            }
            if (std::find(out.begin(), out.end(), path) == out.end()) out.push_back(path);
        }
    }

    // A file the case reads besides the effect ("mesh": a mesh file, "input": the image a
    // post-process effect reads): relative to the manifest, inside the sandbox.
    void inputFile(const json::Node& n, const char* key, const char* what, std::string& out, const PathSandbox& inputs) {
        std::string file;
        const std::string label = fmt::format("\"{}\" ({})", key, what);
        if (!string(n, label.c_str(), file)) return;
        const std::string path = resolve(file);
        if (!inputs.allows(path)) {
            error(n.position, fmt::format("{} '{}' is outside the sandbox root ({}); --root DIR moves it, "
                                          "--allow-outside-paths lifts it", key, file, inputs.root()));
            return;
        }
        out = path;
    }
    void mesh(const json::Node& n, std::string& out, const PathSandbox& inputs) { inputFile(n, "mesh", "a mesh file", out, inputs); }

    void time(const json::Node& n, float& out) {
        double v = 0;
        if (!number(n, "\"time\"", v)) return;
        if (!std::isfinite(v) || v < 0 || v > 1e7)
            error(n.position, "\"time\" is seconds, 0..10000000");
        else
            out = float(v);
    }

    void size(const json::Node& s, RenderRequest& request) {
        bool good = s.kind == json::Kind::Array && s.items.size() == 2;
        for (size_t i = 0; good && i < 2; ++i)
            good = s.items[i].kind == json::Kind::Number && s.items[i].integral && s.items[i].number >= 1 &&
                   s.items[i].number <= 16384;
        if (good) {
            request.width = uint32_t(s.items[0].number);
            request.height = uint32_t(s.items[1].number);
        } else {
            error(s.position, "\"size\" must be [width, height], integers 1..16384");
        }
    }

    // The keys a case and the manifest's "defaults" share, applied over what `tc` holds.
    void sharedKeys(const json::Node& c, TestCase& tc, const PathSandbox& inputs) {
        RenderRequest& q = tc.request;
        if (const auto* m = c.find("technique")) string(m->value, "\"technique\"", q.technique);
        if (const auto* m = c.find("scene")) string(m->value, "\"scene\"", q.scene);
        if (const auto* m = c.find("size")) size(m->value, q);
        if (const auto* m = c.find("camera")) camera(m->value, q.camera);
        if (const auto* m = c.find("params")) parametersMerged(m->value, q.parameters);
        if (const auto* m = c.find("textures")) textures(m->value, q.textures, inputs);
        if (const auto* m = c.find("defines")) defines(m->value, q.loadOptions.defines);
        if (const auto* m = c.find("includeDirs")) includeDirs(m->value, q.loadOptions.includeDirs, inputs);
        if (const auto* m = c.find("time")) time(m->value, q.time);
        if (const auto* m = c.find("mesh")) mesh(m->value, q.meshPath, inputs);
        if (const auto* m = c.find("input")) inputFile(m->value, "input", "an image file", q.inputImage, inputs);
        if (const auto* m = c.find("allowMissingTextures")) {
            if (m->value.kind == json::Kind::Bool) q.allowMissingTextures = m->value.boolean;
            else error(m->value.position, "\"allowMissingTextures\" must be true or false");
        }
        if (const auto* m = c.find("tolerance")) tolerance(m->value, tc.tolerance);
    }

    fs::path m_dir;

private:
    std::string m_path;
    Diagnostics& m_d;
};

}  // namespace

TestManifest parseTestManifest(const std::string& text, const std::string& path, const ManifestPaths& paths) {
    TestManifest manifest;
    const PathSandbox inputs(path, paths.root, {}, paths.allowPathsOutside);
    const PathSandbox goldens(path, PathSandbox::folderOf(path).empty() ? "." : PathSandbox::folderOf(path), {},
                              paths.allowPathsOutside);
    Diagnostics& d = manifest.diagnostics;
    json::ParseResult parsed = json::parse(text);
    if (!parsed.root) {
        d.error({path, parsed.error->position.line, parsed.error->position.column}, parsed.error->message);
        return manifest;
    }
    ManifestReader r(path, d);
    const json::Node& root = *parsed.root;
    if (root.kind != json::Kind::Object) {
        r.error(root.position, "a test manifest is an object with a \"cases\" array");
        return manifest;
    }
    r.checkKeys(root, {"$schema", "cases", "defaults", "tolerance"}, "the manifest");
    // What every case starts from: the top-level "tolerance" (kept from the first format),
    // then the "defaults" object, which takes every key a case takes but name, effect, golden.
    TestCase defaults;
    if (const auto* t = root.find("tolerance")) r.tolerance(t->value, defaults.tolerance);
    if (const auto* m = root.find("defaults")) {
        if (m->value.kind != json::Kind::Object) {
            r.error(m->value.position, "\"defaults\" must be an object of case keys");
        } else {
            r.checkKeys(m->value, {"technique", "scene", "camera", "size", "params", "textures", "defines", "includeDirs",
                                   "time", "mesh", "input", "tolerance", "allowMissingTextures"},
                        "the defaults (every case key but name, effect and golden)");
            r.sharedKeys(m->value, defaults, inputs);
        }
    }
    if (const auto* s = root.find("$schema"); s && s->value.kind != json::Kind::String)
        r.error(s->value.position, "\"$schema\" must be a string");
    const auto* cases = root.find("cases");
    if (!cases || cases->value.kind != json::Kind::Array) {
        r.error(cases ? cases->value.position : root.position, "the manifest needs a \"cases\" array");
        return manifest;
    }
    if (d.hasErrors()) return manifest;  // a wrong default would be reported once per case
    std::set<std::string> names;
    for (const json::Node& c : cases->value.items) {
        if (c.kind != json::Kind::Object) {
            r.error(c.position, "each case is an object");
            continue;
        }
        r.checkKeys(c, {"name", "effect", "technique", "scene", "camera", "size", "params", "textures", "defines",
                        "includeDirs", "time", "mesh", "input", "golden", "tolerance", "allowMissingTextures"},
                    "a case");
        TestCase tc = defaults;
        tc.location = r.at(c.position);
        tc.request.origin = tc.location;
        bool ok = true;
        const auto* name = c.find("name");
        const auto* effect = c.find("effect");
        const auto* golden = c.find("golden");
        if (!name || !effect || !golden) {
            r.error(c.position, "a case needs \"name\", \"effect\" and \"golden\"");
            continue;
        }
        ok = r.string(name->value, "\"name\"", tc.name) && ok;
        if (ok && !names.insert(tc.name).second) {
            r.error(name->value.position, fmt::format("duplicate case name '{}'", tc.name));
            ok = false;
        }
        std::string effectFile, file;
        if (r.string(effect->value, "\"effect\"", effectFile)) tc.request.effectPath = r.resolve(effectFile); else ok = false;
        if (r.string(golden->value, "\"golden\"", file)) tc.goldenPath = r.resolve(file); else ok = false;
        if (ok && !inputs.allows(tc.request.effectPath)) {
            r.error(effect->value.position, fmt::format("effect '{}' is outside the sandbox root ({}); --root DIR moves "
                                                        "it, --allow-outside-paths lifts it", effectFile, inputs.root()));
            ok = false;
        }
        if (ok && !goldens.allows(tc.goldenPath)) {
            r.error(golden->value.position, fmt::format("golden '{}' is outside the manifest's folder; --update-goldens "
                                                        "writes goldens only there (--allow-outside-paths lifts it)",
                                                        file));
            ok = false;
        }
        if (ok && (PathSandbox::resolved(tc.goldenPath) == PathSandbox::resolved(tc.request.effectPath) ||
                   PathSandbox::resolved(tc.goldenPath) == PathSandbox::resolved(path))) {
            r.error(golden->value.position, fmt::format("golden '{}' is the case's effect or the manifest itself", file));
            ok = false;
        }
        const size_t errorsBefore = d.errorCount();
        r.sharedKeys(c, tc, inputs);
        if (ok && d.errorCount() == errorsBefore) {
            const std::string goldenResolved = PathSandbox::resolved(tc.goldenPath);
            for (const auto& t : tc.request.textures)
                if (PathSandbox::resolved(t.path) == goldenResolved)
                    d.error(t.location, fmt::format("texture '{}' is the case's golden", t.path));
            if (!tc.request.meshPath.empty() && PathSandbox::resolved(tc.request.meshPath) == goldenResolved)
                r.error(golden->value.position, fmt::format("golden '{}' is the case's mesh", file));
            if (!tc.request.inputImage.empty() && PathSandbox::resolved(tc.request.inputImage) == goldenResolved)
                r.error(golden->value.position, fmt::format("golden '{}' is the case's input image", file));
        }
        if (d.errorCount() != errorsBefore) ok = false;
        if (ok) manifest.cases.push_back(std::move(tc));
    }
    return manifest;
}

TestManifest loadTestManifest(const std::string& path, const ManifestPaths& paths) {
    DiskFileSystem disk;
    auto text = disk.readFile(path);
    if (!text) {
        TestManifest m;
        m.diagnostics.error({path, 0, 0}, "cannot read test manifest (missing or unreadable)");
        return m;
    }
    return parseTestManifest(*text, path, paths);
}

}  // namespace fxrt::cli
