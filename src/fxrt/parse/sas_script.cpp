#include "fxrt/parse/sas_script.h"

#include <cmath>
#include <cstdlib>
#include <string>

#include <fmt/format.h>

namespace fxrt {
namespace {

constexpr uint32_t kMaxLoopCount = 4096;  // a typo'd count must not hang a render

std::string trim(std::string_view s) {
    const size_t b = s.find_first_not_of(" \t\r\n");
    if (b == std::string_view::npos) return {};
    const size_t e = s.find_last_not_of(" \t\r\n");
    return std::string(s.substr(b, e - b + 1));
}

bool startsWithNoCase(std::string_view s, std::string_view prefix) {
    return s.size() >= prefix.size() && equalsIgnoreCase(s.substr(0, prefix.size()), prefix);
}

struct Command {
    std::string key, value;
};

std::vector<Command> splitScript(std::string_view script) {
    std::vector<Command> out;
    size_t start = 0;
    while (start < script.size()) {
        size_t end = script.find(';', start);
        if (end == std::string_view::npos) end = script.size();
        const std::string command = trim(script.substr(start, end - start));
        start = end + 1;
        if (command.empty()) continue;
        const size_t eq = command.find('=');
        out.push_back({trim(std::string_view(command).substr(0, eq)),
                       eq == std::string::npos ? std::string() : trim(std::string_view(command).substr(eq + 1))});
    }
    return out;
}

const Annotation* scriptAnnotation(const std::vector<Annotation>& annotations) {
    const Annotation* a = findAnnotation(annotations, "Script");
    return a && a->value.type.base == BaseType::String ? a : nullptr;
}

class ScriptReader {
public:
    ScriptReader(EffectDesc& effect, const ScriptOptions& options, Diagnostics& diagnostics)
        : m_effect(effect), m_options(options), m_d(diagnostics) {}

    void run() {
        readStandardsGlobal();
        for (auto& tech : m_effect.techniques) {
            for (auto& pass : tech.passes)
                if (const Annotation* a = scriptAnnotation(pass.annotations)) readPass(pass, *a);
            if (const Annotation* a = scriptAnnotation(tech.annotations)) readTechnique(tech, *a);
        }
    }

private:
    EffectDesc& m_effect;
    const ScriptOptions& m_options;
    Diagnostics& m_d;
    SourceLocation m_at;

    // State the ClearSet* commands set for the Clear commands after them.
    struct ClearValues {
        std::optional<std::array<float, 4>> color;
        std::optional<float> depth;
        std::optional<uint32_t> stencil;
    };

    void error(const std::string& message) { m_d.error(m_at, message); }

    // A target command; true when `key` was one (whether or not its value was good).
    bool targetCommand(const Command& c, std::optional<uint32_t>& slot, std::optional<TargetBinding>& binding, bool& depth) {
        if (startsWithNoCase(c.key, "RenderColorTarget")) {
            const std::string digits = c.key.substr(17);
            slot = 0;
            if (!digits.empty()) {
                if (digits.size() != 1 || digits[0] < '0' || digits[0] > '7') {
                    error(fmt::format("unknown Script command '{}' (colour target slots are RenderColorTarget0..7)", c.key));
                    slot.reset();
                    return true;
                }
                slot = uint32_t(digits[0] - '0');
            }
            depth = false;
            if (!c.value.empty()) binding = target(c.value, RenderTargetKind::Color);
            if (!c.value.empty() && !binding) slot.reset();
            return true;
        }
        if (equalsIgnoreCase(c.key, "RenderDepthStencilTarget")) {
            slot = 0;
            depth = true;
            if (!c.value.empty()) binding = target(c.value, RenderTargetKind::DepthStencil);
            if (!c.value.empty() && !binding) slot.reset();
            return true;
        }
        return false;
    }

    // A ClearSet*/Clear command into `values`/`clear`; true when `key` was one.
    bool clearCommand(const Command& c, ClearValues& values, std::optional<ScriptStep>& clear) {
        if (equalsIgnoreCase(c.key, "ClearSetColor")) {
            if (auto v = value(c.value, 4)) values.color = std::array<float, 4>{float((*v)[0]), float((*v)[1]), float((*v)[2]), float((*v)[3])};
            return true;
        }
        if (equalsIgnoreCase(c.key, "ClearSetDepth")) {
            if (auto v = value(c.value, 1)) values.depth = float((*v)[0]);
            return true;
        }
        if (equalsIgnoreCase(c.key, "ClearSetStencil")) {
            if (auto v = value(c.value, 1)) {
                const double stencil = (*v)[0];
                if (!(stencil >= 0 && stencil <= 255) || stencil != std::floor(stencil))
                    error(fmt::format("ClearSetStencil '{}' is {}; a stencil value is 0..255", c.value, stencil));
                else
                    values.stencil = uint32_t(stencil);
            }
            return true;
        }
        if (equalsIgnoreCase(c.key, "Clear")) {
            ScriptStep step;
            step.op = ScriptStep::Op::Clear;
            step.location = m_at;
            if (equalsIgnoreCase(c.value, "Color")) step.clearColor = values.color.value_or(std::array<float, 4>{0, 0, 0, 0});
            else if (equalsIgnoreCase(c.value, "Depth")) step.clearDepth = values.depth.value_or(1.0f);
            else if (equalsIgnoreCase(c.value, "Stencil")) step.clearStencil = values.stencil.value_or(0);
            else {
                error(fmt::format("Clear={} must be Color, Depth or Stencil", c.value));
                return true;
            }
            clear = step;
            return true;
        }
        return false;
    }

    static bool hostOnlyCommand(const Command& c) {
        for (std::string_view k : {"ScriptSignature", "ScriptOrder", "ScriptClass", "Hide", "RenderPort", "Technique", "GeometryList"})
            if (equalsIgnoreCase(c.key, k)) return true;
        return false;
    }

    void unknownCommand(const Command& c, const std::vector<std::string_view>& commands) {
        const std::string near = closestMatch(c.key, commands);
        error(fmt::format("unknown Script command '{}'{}", c.key, near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
    }

    void readPass(PassDesc& pass, const Annotation& script) {
        m_at = script.location;
        PassTargets targets;
        bool anyTarget = false, namedTarget = false, drawSeen = false;
        PassDraw draw = PassDraw::Nothing;
        ClearValues values;
        bool clearColor = false, clearDepth = false, clearStencil = false;
        for (const Command& c : splitScript(script.value.text)) {
            std::optional<uint32_t> slot;
            std::optional<TargetBinding> binding;
            bool depth = false;
            std::optional<ScriptStep> clear;
            if (targetCommand(c, slot, binding, depth)) {
                anyTarget = namedTarget = true;
                if (!slot) continue;
                if (depth) {
                    targets.depthTarget = binding;
                } else if (!binding) {
                    if (*slot < targets.colorTargets.size()) targets.colorTargets.resize(*slot);
                } else {
                    if (targets.colorTargets.size() <= *slot) targets.colorTargets.resize(*slot + 1);
                    targets.colorTargets[*slot] = *binding;
                }
            } else if (clearCommand(c, values, clear)) {
                if (!clear) continue;
                anyTarget = true;
                clearColor = clearColor || clear->clearColor.has_value();
                clearDepth = clearDepth || clear->clearDepth.has_value();
                clearStencil = clearStencil || clear->clearStencil.has_value();
            } else if (equalsIgnoreCase(c.key, "Draw")) {
                drawSeen = true;
                if (equalsIgnoreCase(c.value, "Geometry")) draw = PassDraw::Geometry;
                else if (equalsIgnoreCase(c.value, "Buffer")) draw = PassDraw::Buffer;
                else error(fmt::format("Draw={} must be Geometry or Buffer", c.value));
            } else if (startsWithNoCase(c.key, "Loop") || equalsIgnoreCase(c.key, "Pass")) {
                pass.unsupported.push_back({m_at, fmt::format("Script command '{}' inside a pass is not supported "
                                                              "(loops and Pass= belong in the technique's Script)", c.key)});
            } else if (equalsIgnoreCase(c.key, "ScriptExternal") || hostOnlyCommand(c)) {
                // host-side commands: nothing for the pass itself
            } else {
                unknownCommand(c, {"RenderColorTarget0", "RenderDepthStencilTarget", "ClearSetColor", "ClearSetDepth",
                                   "ClearSetStencil", "Clear", "Draw"});
            }
        }
        // The clear values in force at the end of the script (the order SAS hosts use).
        if (clearColor) targets.clearColor = values.color.value_or(std::array<float, 4>{0, 0, 0, 0});
        if (clearDepth) targets.clearDepth = values.depth.value_or(1.0f);
        if (clearStencil) targets.clearStencil = values.stencil.value_or(0);
        targets.keepCurrentTargets = !namedTarget;
        if (anyTarget && m_options.passTargets) pass.targets = std::move(targets);
        // A pass Script without Draw draws nothing (it clears); no Script: Draw=Geometry.
        pass.draw = drawSeen ? draw : PassDraw::Nothing;
    }

    void readTechnique(TechniqueDesc& tech, const Annotation& script) {
        m_at = script.location;
        std::vector<ScriptStep> steps;
        ClearValues values;
        uint32_t openLoops = 0;
        for (const Command& c : splitScript(script.value.text)) {
            std::optional<uint32_t> slot;
            std::optional<TargetBinding> binding;
            bool depth = false;
            std::optional<ScriptStep> clear;
            ScriptStep step;
            step.location = m_at;
            if (targetCommand(c, slot, binding, depth)) {
                if (!slot) continue;
                step.op = depth ? ScriptStep::Op::DepthTarget : ScriptStep::Op::ColorTarget;
                step.slot = *slot;
                step.target = binding;
                steps.push_back(step);
            } else if (clearCommand(c, values, clear)) {
                if (clear) steps.push_back(*clear);
            } else if (equalsIgnoreCase(c.key, "Pass")) {
                step.op = ScriptStep::Op::RunPass;
                for (uint32_t i = 0; i < tech.passes.size(); ++i)
                    if (!tech.passes[i].name.empty() && tech.passes[i].name == c.value) step.pass = i;
                if (step.pass == kNoIndex) {
                    std::vector<std::string_view> names;
                    for (const auto& p : tech.passes)
                        if (!p.name.empty()) names.push_back(p.name);
                    const std::string near = closestMatch(c.value, names);
                    error(fmt::format("technique '{}' has no pass '{}' (Script Pass=){}", tech.name, c.value,
                                      near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
                    continue;
                }
                steps.push_back(step);
            } else if (equalsIgnoreCase(c.key, "LoopByCount")) {
                step.op = ScriptStep::Op::LoopByCount;
                if (!loopCount(c.value, step)) continue;
                ++openLoops;
                steps.push_back(step);
            } else if (equalsIgnoreCase(c.key, "LoopGetIndex")) {
                step.op = ScriptStep::Op::LoopGetIndex;
                step.parameter = m_effect.findParameter(c.value);
                if (step.parameter == kNoIndex || !m_effect.parameters[step.parameter].type.isNumeric() ||
                    m_effect.parameters[step.parameter].type.componentCount() != 1) {
                    error(fmt::format("LoopGetIndex={} must name a scalar parameter of the effect", c.value));
                    continue;
                }
                if (openLoops == 0) {
                    error("LoopGetIndex outside a LoopByCount ... LoopEnd");
                    continue;
                }
                steps.push_back(step);
            } else if (equalsIgnoreCase(c.key, "LoopEnd")) {
                if (openLoops == 0) {
                    error("LoopEnd without a LoopByCount before it");
                    continue;
                }
                --openLoops;
                step.op = ScriptStep::Op::LoopEnd;
                steps.push_back(step);
            } else if (equalsIgnoreCase(c.key, "ScriptExternal")) {
                // `ScriptExternal=color` (or empty): the scene drawn before this effect.
                step.op = ScriptStep::Op::DrawScene;
                steps.push_back(step);
            } else if (equalsIgnoreCase(c.key, "Draw")) {
                error("Draw= belongs in a pass's Script; a technique's Script runs passes with Pass=");
            } else if (hostOnlyCommand(c)) {
                // nothing to run
            } else {
                unknownCommand(c, {"RenderColorTarget0", "RenderDepthStencilTarget", "ClearSetColor", "ClearSetDepth",
                                   "ClearSetStencil", "Clear", "Pass", "LoopByCount", "LoopGetIndex", "LoopEnd",
                                   "ScriptExternal"});
            }
        }
        if (openLoops != 0) {
            error(fmt::format("technique '{}' Script: {} LoopByCount without LoopEnd", tech.name, openLoops));
            return;
        }
        tech.script = std::move(steps);
    }

    bool loopCount(const std::string& text, ScriptStep& step) {
        char* end = nullptr;
        const long literal = std::strtol(text.c_str(), &end, 10);
        if (!text.empty() && end && *end == '\0') {
            if (literal < 0 || uint64_t(literal) > kMaxLoopCount) {
                error(fmt::format("LoopByCount={} is out of range (0..{})", text, kMaxLoopCount));
                return false;
            }
            step.count = uint32_t(literal);
            return true;
        }
        step.parameter = m_effect.findParameter(text);
        if (step.parameter == kNoIndex || !m_effect.parameters[step.parameter].type.isNumeric() ||
            m_effect.parameters[step.parameter].type.componentCount() != 1) {
            std::vector<std::string_view> names;
            for (const auto& p : m_effect.parameters) names.push_back(p.name);
            const std::string near = closestMatch(text, names);
            error(fmt::format("LoopByCount={} must be a count or a scalar parameter{}", text,
                              near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
            return false;
        }
        const auto& p = m_effect.parameters[step.parameter];
        const double v = p.defaultValue && !p.defaultValue->numbers.empty() ? p.defaultValue->numbers[0] : 0.0;
        if (!(v >= 0 && v <= kMaxLoopCount)) {
            error(fmt::format("LoopByCount={}: its value {} is out of range (0..{})", text, v, kMaxLoopCount));
            return false;
        }
        step.count = uint32_t(v);
        return true;
    }

    std::optional<TargetBinding> target(const std::string& value, RenderTargetKind kind) {
        std::string name = value;
        int32_t layer = -1;
        const size_t bracket = value.find('[');
        if (bracket != std::string::npos) {
            name = trim(std::string_view(value).substr(0, bracket));
            const size_t close = value.find(']', bracket);
            const std::string digits =
                trim(std::string_view(value).substr(bracket + 1, close == std::string::npos ? std::string::npos : close - bracket - 1));
            char* end = nullptr;
            const long n = std::strtol(digits.c_str(), &end, 10);
            if (close == std::string::npos || digits.empty() || *end != '\0' || n < 0 || n > 65535) {
                error(fmt::format("bad layer index in Script target '{}'", value));
                return std::nullopt;
            }
            layer = int32_t(n);
        }
        const uint32_t index = m_effect.findTexture(name);
        if (index == kNoIndex) {
            std::vector<std::string_view> names;
            for (const auto& t : m_effect.textures)
                if (t.renderTarget) names.push_back(t.name);
            const std::string near = closestMatch(name, names);
            error(fmt::format("unknown render target '{}' in Script{}", name,
                              near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
            return std::nullopt;
        }
        const TextureDesc& t = m_effect.textures[index];
        if (!t.renderTarget || t.renderTarget->kind != kind) {
            error(fmt::format("'{}' is not declared as a {} (semantic {})", name,
                              kind == RenderTargetKind::Color ? "colour target" : "depth-stencil target",
                              kind == RenderTargetKind::Color ? "RENDERCOLORTARGET" : "RENDERDEPTHSTENCILTARGET"));
            return std::nullopt;
        }
        if (layer >= 0 && uint32_t(layer) >= t.renderTarget->layers) {
            error(fmt::format("layer {} of '{}' does not exist (it has {})", layer, name, t.renderTarget->layers));
            return std::nullopt;
        }
        return TargetBinding{index, layer};
    }

    std::optional<std::vector<double>> value(const std::string& name, size_t want) {
        std::vector<double> v;
        const uint32_t index = m_effect.findParameter(name);
        if (index != kNoIndex) {
            const ParameterDesc& p = m_effect.parameters[index];
            if (p.defaultValue) v = p.defaultValue->numbers;
        } else if (auto c = m_options.constant ? m_options.constant(name) : std::nullopt) {
            v = *c;  // `const float4 ClearColor = ...;`: a constant, not a parameter
        } else {
            std::vector<std::string_view> names;
            for (const auto& p : m_effect.parameters) names.push_back(p.name);
            const std::string near = closestMatch(name, names);
            error(fmt::format("unknown parameter '{}' in Script{}", name, near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
            return std::nullopt;
        }
        if (v.empty()) v.assign(want, 0.0);
        if (want == 4 && v.size() == 3) v.push_back(1.0);
        if (v.size() < want) {
            error(fmt::format("parameter '{}' has {} values; the Script needs {}", name, v.size(), want));
            return std::nullopt;
        }
        return v;
    }

    void readStandardsGlobal() {
        for (const auto& p : m_effect.parameters) {
            if (!equalsIgnoreCase(p.semantic, "STANDARDSGLOBAL")) continue;
            SasGlobal sas;
            sas.location = p.location;
            auto text = [&](const char* name) -> const Annotation* {
                const Annotation* a = findAnnotation(p.annotations, name);
                return a && a->value.type.base == BaseType::String ? a : nullptr;
            };
            if (const Annotation* a = text("ScriptClass")) {
                const std::string v = trim(a->value.text);
                if (equalsIgnoreCase(v, "object")) sas.scriptClass = ScriptClass::Object;
                else if (equalsIgnoreCase(v, "scene")) sas.scriptClass = ScriptClass::Scene;
                else if (equalsIgnoreCase(v, "sceneorobject")) sas.scriptClass = ScriptClass::SceneOrObject;
                else m_d.warning(a->location, fmt::format("ScriptClass '{}' is not object, scene or sceneorobject; read as object", v));
            }
            if (const Annotation* a = text("ScriptOrder")) {
                const std::string v = trim(a->value.text);
                if (equalsIgnoreCase(v, "standard")) sas.scriptOrder = ScriptOrder::Standard;
                else if (equalsIgnoreCase(v, "preprocess")) sas.scriptOrder = ScriptOrder::PreProcess;
                else if (equalsIgnoreCase(v, "postprocess")) sas.scriptOrder = ScriptOrder::PostProcess;
                else m_d.warning(a->location, fmt::format("ScriptOrder '{}' is not standard, preprocess or postprocess; read as standard", v));
            }
            if (const Annotation* a = text("Script")) {
                m_at = a->location;
                for (const Command& c : splitScript(a->value.text)) {
                    if (!equalsIgnoreCase(c.key, "Technique")) continue;
                    // `Technique=?Main:Fallback;`: the first that exists.
                    std::string list = c.value;
                    if (!list.empty() && list[0] == '?') list = list.substr(1);
                    std::vector<std::string> names;
                    for (size_t s = 0; s <= list.size();) {
                        size_t e = list.find(':', s);
                        if (e == std::string::npos) e = list.size();
                        names.push_back(trim(std::string_view(list).substr(s, e - s)));
                        s = e + 1;
                    }
                    for (const auto& n : names)
                        if (sas.technique == kNoIndex) sas.technique = m_effect.findTechnique(n);
                    if (sas.technique == kNoIndex)
                        m_d.warning(a->location, fmt::format("STANDARDSGLOBAL Script names technique '{}', which the effect "
                                                             "does not have; the first runnable technique is used", c.value));
                }
            }
            m_effect.sas = sas;
            return;
        }
    }
};

std::string targetText(const EffectDesc& effect, const std::optional<TargetBinding>& b) {
    if (!b) return "";
    std::string s = b->texture < effect.textures.size() ? effect.textures[b->texture].name : "?";
    if (b->layer >= 0) s += fmt::format("[{}]", b->layer);
    return s;
}

}  // namespace

void resolveSasScripts(EffectDesc& effect, const ScriptOptions& options, Diagnostics& diagnostics) {
    ScriptReader(effect, options, diagnostics).run();
}

std::string describeScriptStep(const EffectDesc& effect, const TechniqueDesc& technique, const ScriptStep& s) {
    auto countText = [&] {
        return s.parameter < effect.parameters.size() ? fmt::format("{} ({})", effect.parameters[s.parameter].name, s.count)
                                                      : std::to_string(s.count);
    };
    switch (s.op) {
        case ScriptStep::Op::ColorTarget: return fmt::format("RenderColorTarget{}={}", s.slot, targetText(effect, s.target));
        case ScriptStep::Op::DepthTarget: return fmt::format("RenderDepthStencilTarget={}", targetText(effect, s.target));
        case ScriptStep::Op::Clear:
            if (s.clearColor)
                return fmt::format("Clear=Color ({}, {}, {}, {})", (*s.clearColor)[0], (*s.clearColor)[1], (*s.clearColor)[2],
                                   (*s.clearColor)[3]);
            if (s.clearDepth) return fmt::format("Clear=Depth ({})", *s.clearDepth);
            return fmt::format("Clear=Stencil ({})", s.clearStencil.value_or(0));
        case ScriptStep::Op::RunPass:
            return fmt::format("Pass={}", s.pass < technique.passes.size() ? technique.passes[s.pass].name : "?");
        case ScriptStep::Op::LoopByCount: return fmt::format("LoopByCount={}", countText());
        case ScriptStep::Op::LoopGetIndex:
            return fmt::format("LoopGetIndex={}", s.parameter < effect.parameters.size() ? effect.parameters[s.parameter].name : "?");
        case ScriptStep::Op::LoopEnd: return "LoopEnd";
        case ScriptStep::Op::DrawScene: return "ScriptExternal=color";
    }
    return "?";
}

}  // namespace fxrt
