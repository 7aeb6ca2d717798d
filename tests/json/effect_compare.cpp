#include "effect_compare.h"

#include <sstream>

#include <fmt/format.h>

namespace fxrt::test {
namespace {

std::string show(const std::string& s) { return "\"" + s + "\""; }
std::string show(bool b) { return b ? "true" : "false"; }
template <class T> std::string show(const T& v) requires std::is_arithmetic_v<T> { return fmt::format("{}", v); }
template <class E> std::string show(const E& v) requires std::is_enum_v<E> { return std::string(toString(v)); }
std::string show(const std::array<float, 4>& c) { return fmt::format("[{}, {}, {}, {}]", c[0], c[1], c[2], c[3]); }
std::string show(const ValueType& t) {
    return fmt::format("{{{} {}x{} [{}] {}}}", toString(t.base), t.rows, t.columns, t.arraySize, toString(t.textureKind));
}
std::string show(const std::vector<double>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt::format("{}", v[i]);
    return s + "]";
}
template <class T> std::string show(const std::optional<T>& v) { return v ? show(*v) : std::string("unset"); }

class Comparer {
public:
    std::string result;

    template <class T> void field(const std::string& where, const T& a, const T& b) {
        if (!result.empty() || a == b) return;
        result = where + ": " + show(a) + " vs " + show(b);
    }
    void count(const std::string& where, size_t a, size_t b) {
        if (!result.empty() || a == b) return;
        result = where + ": " + std::to_string(a) + " vs " + std::to_string(b) + " items";
    }

    void value(const std::string& w, const Value& a, const Value& b) {
        field(w + ".type", a.type, b.type);
        field(w + ".numbers", a.numbers, b.numbers);
        field(w + ".text", a.text, b.text);
    }
    void value(const std::string& w, const std::optional<Value>& a, const std::optional<Value>& b) {
        field(w + " (present)", a.has_value(), b.has_value());
        if (a && b) value(w, *a, *b);
    }
    void annotations(const std::string& w, const std::vector<Annotation>& a, const std::vector<Annotation>& b) {
        count(w + ".annotations", a.size(), b.size());
        for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
            std::string at = fmt::format("{}.annotations[{}]", w, i);
            field(at + ".name", a[i].name, b[i].name);
            value(at + ".value", a[i].value, b[i].value);
        }
    }
    void stencil(const std::string& w, const StencilFace& a, const StencilFace& b) {
        field(w + ".func", a.func, b.func);
        field(w + ".fail", a.fail, b.fail);
        field(w + ".depthFail", a.depthFail, b.depthFail);
        field(w + ".pass", a.pass, b.pass);
    }
    void renderState(const std::string& w, const RenderState& a, const RenderState& b) {
#define FXRT_RS(f) field(w + "." #f, a.f, b.f)
        FXRT_RS(cullMode); FXRT_RS(fillMode); FXRT_RS(zEnable); FXRT_RS(zWriteEnable); FXRT_RS(zFunc);
        FXRT_RS(depthBias); FXRT_RS(slopeScaleDepthBias); FXRT_RS(depthClipEnable); FXRT_RS(scissorTestEnable);
        FXRT_RS(alphaBlendEnable); FXRT_RS(separateAlphaBlendEnable); FXRT_RS(srcBlend); FXRT_RS(destBlend);
        FXRT_RS(srcBlendAlpha); FXRT_RS(destBlendAlpha); FXRT_RS(blendOp); FXRT_RS(blendOpAlpha);
        FXRT_RS(blendFactor); FXRT_RS(alphaToCoverageEnable); FXRT_RS(alphaTestEnable); FXRT_RS(alphaFunc);
        FXRT_RS(alphaRef); FXRT_RS(stencilEnable); FXRT_RS(twoSidedStencilMode); FXRT_RS(stencilRef);
        FXRT_RS(stencilMask); FXRT_RS(stencilWriteMask); FXRT_RS(srgbWriteEnable);
        FXRT_RS(multisampleEnable); FXRT_RS(antialiasedLineEnable);
#undef FXRT_RS
        field(w + ".colorWriteMask", a.colorWriteMask ? std::optional<int>(*a.colorWriteMask) : std::nullopt,
              b.colorWriteMask ? std::optional<int>(*b.colorWriteMask) : std::nullopt);
        stencil(w + ".stencilFront", a.stencilFront, b.stencilFront);
        stencil(w + ".stencilBack", a.stencilBack, b.stencilBack);
        for (size_t i = 0; i < a.targetBlendEnable.size(); ++i) {
            const std::string target = fmt::format("{}.targets[{}]", w, i + 1);
            field(target + ".blendEnable", a.targetBlendEnable[i], b.targetBlendEnable[i]);
            auto mask = [](const std::optional<uint8_t>& m) { return m ? std::optional<int>(*m) : std::nullopt; };
            field(target + ".colorWriteMask", mask(a.targetColorWriteMask[i]), mask(b.targetColorWriteMask[i]));
        }
    }
    void binding(const std::string& w, const TargetBinding& a, const TargetBinding& b) {
        field(w + ".texture", a.texture, b.texture);
        field(w + ".layer", a.layer, b.layer);
    }
    void pass(const std::string& w, const PassDesc& a, const PassDesc& b) {
        field(w + ".name", a.name, b.name);
        annotations(w, a.annotations, b.annotations);
        count(w + ".shaders", a.shaders.size(), b.shaders.size());
        for (size_t i = 0; i < a.shaders.size() && i < b.shaders.size(); ++i) {
            std::string at = fmt::format("{}.shaders[{}]", w, i);
            field(at + ".stage", a.shaders[i].stage, b.shaders[i].stage);
            field(at + ".kind", a.shaders[i].kind, b.shaders[i].kind);
            field(at + ".entryPoint", a.shaders[i].entryPoint, b.shaders[i].entryPoint);
            field(at + ".profile", a.shaders[i].profile, b.shaders[i].profile);
            count(at + ".uniformArguments", a.shaders[i].uniformArguments.size(), b.shaders[i].uniformArguments.size());
            for (size_t j = 0; j < a.shaders[i].uniformArguments.size() && j < b.shaders[i].uniformArguments.size(); ++j)
                field(fmt::format("{}.uniformArguments[{}]", at, j), a.shaders[i].uniformArguments[j],
                      b.shaders[i].uniformArguments[j]);
        }
        renderState(w + ".renderState", a.renderState, b.renderState);
        field(w + ".targets (present)", a.targets.has_value(), b.targets.has_value());
        if (a.targets && b.targets) {
            const auto &ta = *a.targets, &tb = *b.targets;
            count(w + ".targets.colorTargets", ta.colorTargets.size(), tb.colorTargets.size());
            for (size_t i = 0; i < ta.colorTargets.size() && i < tb.colorTargets.size(); ++i)
                binding(fmt::format("{}.targets.colorTargets[{}]", w, i), ta.colorTargets[i], tb.colorTargets[i]);
            field(w + ".targets.depthTarget (present)", ta.depthTarget.has_value(), tb.depthTarget.has_value());
            if (ta.depthTarget && tb.depthTarget) binding(w + ".targets.depthTarget", *ta.depthTarget, *tb.depthTarget);
            field(w + ".targets.clearColor", ta.clearColor, tb.clearColor);
            field(w + ".targets.clearDepth", ta.clearDepth, tb.clearDepth);
            field(w + ".targets.clearStencil", ta.clearStencil, tb.clearStencil);
            field(w + ".targets.keepCurrentTargets", ta.keepCurrentTargets, tb.keepCurrentTargets);
        }
        field(w + ".draw", int(a.draw), int(b.draw));
        count(w + ".unsupported", a.unsupported.size(), b.unsupported.size());
        for (size_t i = 0; i < a.unsupported.size() && i < b.unsupported.size(); ++i)
            field(fmt::format("{}.unsupported[{}]", w, i), a.unsupported[i].reason, b.unsupported[i].reason);
    }

    void effect(const EffectDesc& a, const EffectDesc& b) {
        count("parameters", a.parameters.size(), b.parameters.size());
        for (size_t i = 0; i < a.parameters.size() && i < b.parameters.size(); ++i) {
            const auto &pa = a.parameters[i], &pb = b.parameters[i];
            std::string w = fmt::format("parameters[{}] ({})", i, pa.name);
            field(w + ".name", pa.name, pb.name);
            field(w + ".type", pa.type, pb.type);
            field(w + ".semantic", pa.semantic, pb.semantic);
            annotations(w, pa.annotations, pb.annotations);
            value(w + ".defaultValue", pa.defaultValue, pb.defaultValue);
            field(w + ".shared", pa.shared, pb.shared);
            field(w + ".constantBuffer", pa.constantBuffer, pb.constantBuffer);
        }
        count("textures", a.textures.size(), b.textures.size());
        for (size_t i = 0; i < a.textures.size() && i < b.textures.size(); ++i) {
            const auto &ta = a.textures[i], &tb = b.textures[i];
            std::string w = fmt::format("textures[{}] ({})", i, ta.name);
            field(w + ".name", ta.name, tb.name);
            field(w + ".kind", ta.kind, tb.kind);
            field(w + ".semantic", ta.semantic, tb.semantic);
            annotations(w, ta.annotations, tb.annotations);
            field(w + ".resourceFile", ta.resourceFile, tb.resourceFile);
            field(w + ".renderTarget (present)", ta.renderTarget.has_value(), tb.renderTarget.has_value());
            if (ta.renderTarget && tb.renderTarget) {
                const auto &ra = *ta.renderTarget, &rb = *tb.renderTarget;
                field(w + ".renderTarget.kind", ra.kind, rb.kind);
                field(w + ".renderTarget.format", ra.format, rb.format);
                field(w + ".renderTarget.width", ra.width, rb.width);
                field(w + ".renderTarget.height", ra.height, rb.height);
                field(w + ".renderTarget.sizeFromViewport", ra.sizeFromViewport, rb.sizeFromViewport);
                if (ra.sizeFromViewport && rb.sizeFromViewport) {
                    field(w + ".renderTarget.viewportRatio[0]", ra.viewportRatio[0], rb.viewportRatio[0]);
                    field(w + ".renderTarget.viewportRatio[1]", ra.viewportRatio[1], rb.viewportRatio[1]);
                }
                field(w + ".renderTarget.layers", ra.layers, rb.layers);
                field(w + ".renderTarget.mipLevels", ra.mipLevels, rb.mipLevels);
            }
        }
        count("samplers", a.samplers.size(), b.samplers.size());
        for (size_t i = 0; i < a.samplers.size() && i < b.samplers.size(); ++i) {
            const auto &sa = a.samplers[i], &sb = b.samplers[i];
            std::string w = fmt::format("samplers[{}] ({})", i, sa.name);
            field(w + ".name", sa.name, sb.name);
            field(w + ".kind", sa.kind, sb.kind);
            field(w + ".d3d10SamplerState", sa.d3d10SamplerState, sb.d3d10SamplerState);
            field(w + ".texture", sa.texture, sb.texture);
            field(w + ".minFilter", sa.minFilter, sb.minFilter);
            field(w + ".magFilter", sa.magFilter, sb.magFilter);
            field(w + ".mipFilter", sa.mipFilter, sb.mipFilter);
            field(w + ".addressU", sa.addressU, sb.addressU);
            field(w + ".addressV", sa.addressV, sb.addressV);
            field(w + ".addressW", sa.addressW, sb.addressW);
            field(w + ".borderColor", sa.borderColor, sb.borderColor);
            field(w + ".maxAnisotropy", sa.maxAnisotropy, sb.maxAnisotropy);
            field(w + ".mipLodBias", sa.mipLodBias, sb.mipLodBias);
            field(w + ".maxMipLevel", sa.maxMipLevel, sb.maxMipLevel);
            field(w + ".comparisonFunc", sa.comparisonFunc, sb.comparisonFunc);
            field(w + ".minLod", sa.minLod, sb.minLod);
            field(w + ".maxLod", sa.maxLod, sb.maxLod);
            field(w + ".srgbTexture", sa.srgbTexture, sb.srgbTexture);
            annotations(w, sa.annotations, sb.annotations);
        }
        count("techniques", a.techniques.size(), b.techniques.size());
        for (size_t i = 0; i < a.techniques.size() && i < b.techniques.size(); ++i) {
            const auto &ta = a.techniques[i], &tb = b.techniques[i];
            std::string w = fmt::format("techniques[{}] ({})", i, ta.name);
            field(w + ".name", ta.name, tb.name);
            field(w + ".syntax", ta.syntax, tb.syntax);
            annotations(w, ta.annotations, tb.annotations);
            count(w + ".passes", ta.passes.size(), tb.passes.size());
            count(w + ".script", ta.script.size(), tb.script.size());
            for (size_t j = 0; j < ta.script.size() && j < tb.script.size(); ++j) {
                const auto &sa = ta.script[j], &sb = tb.script[j];
                const std::string at = fmt::format("{}.script[{}]", w, j);
                field(at + ".op", int(sa.op), int(sb.op));
                field(at + ".slot", sa.slot, sb.slot);
                field(at + ".target (present)", sa.target.has_value(), sb.target.has_value());
                if (sa.target && sb.target) binding(at + ".target", *sa.target, *sb.target);
                field(at + ".clearColor", sa.clearColor, sb.clearColor);
                field(at + ".clearDepth", sa.clearDepth, sb.clearDepth);
                field(at + ".clearStencil", sa.clearStencil, sb.clearStencil);
                field(at + ".pass", sa.pass, sb.pass);
                field(at + ".parameter", sa.parameter, sb.parameter);
                field(at + ".count", sa.count, sb.count);
            }
            for (size_t j = 0; j < ta.passes.size() && j < tb.passes.size(); ++j)
                pass(fmt::format("{}.passes[{}] ({})", w, j, ta.passes[j].name), ta.passes[j], tb.passes[j]);
        }
        annotations("effect", a.annotations, b.annotations);
        field("sas (present)", a.sas.has_value(), b.sas.has_value());
        if (a.sas && b.sas) {
            field("sas.scriptClass", int(a.sas->scriptClass), int(b.sas->scriptClass));
            field("sas.scriptOrder", int(a.sas->scriptOrder), int(b.sas->scriptOrder));
            field("sas.technique", a.sas->technique, b.sas->technique);
        }
        field("defines", a.defines.size(), b.defines.size());
        for (size_t i = 0; i < a.defines.size() && i < b.defines.size(); ++i)
            field(fmt::format("defines[{}]", i), a.defines[i], b.defines[i]);
        if (result.empty()) {
            std::string ha = normalizeHlsl(a.hlsl.text), hb = normalizeHlsl(b.hlsl.text);
            if (ha != hb) {
                size_t i = 0;
                while (i < ha.size() && i < hb.size() && ha[i] == hb[i]) ++i;
                size_t from = i > 40 ? i - 40 : 0;
                result = fmt::format("hlsl.text differs at normalized offset {}: ...{}... vs ...{}...", i,
                                     ha.substr(from, 80), hb.substr(from, 80));
            }
        }
    }
};

bool isLineDirective(std::string_view line) {
    size_t i = line.find_first_not_of(" \t");
    if (i == std::string_view::npos || line[i] != '#') return false;
    i = line.find_first_not_of(" \t", i + 1);
    return i != std::string_view::npos && line.substr(i, 4) == "line";
}

}  // namespace

std::string normalizeHlsl(std::string_view text) {
    std::string out;
    std::istringstream in{std::string(text)};
    std::string line;
    while (std::getline(in, line)) {
        if (isLineDirective(line)) continue;
        std::string collapsed;
        for (char c : line) {
            bool space = c == ' ' || c == '\t' || c == '\r';
            if (space) {
                if (!collapsed.empty() && collapsed.back() != ' ') collapsed += ' ';
            } else {
                if ((c == ';' || c == ',' || c == ')' || c == ']') && !collapsed.empty() && collapsed.back() == ' ') collapsed.pop_back();
                collapsed += c;
            }
        }
        while (!collapsed.empty() && collapsed.back() == ' ') collapsed.pop_back();
        if (collapsed.empty()) continue;
        if (collapsed == ";" && !out.empty()) {
            out.pop_back();  // the newline: a lone ';' joins the line before
            out += ";\n";
            continue;
        }
        out += collapsed;
        out += '\n';
    }
    return out;
}

std::string describeDifference(const EffectDesc& a, const EffectDesc& b) {
    Comparer c;
    c.effect(a, b);
    return c.result;
}

}  // namespace fxrt::test
