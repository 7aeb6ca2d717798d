#include "fxrt/gl/semantic_binding.h"

#include <cctype>
#include <string>

#include "fxrt/core/diagnostic.h"

namespace fxrt::gl {
namespace {

std::string upper(std::string_view s) {
    std::string out;
    for (char c : s) out += char(std::toupper(static_cast<unsigned char>(c)));
    return out;
}

std::optional<AutoSemantic> matrixBase(const std::string& s) {
    if (s == "WORLD") return AutoSemantic::World;
    if (s == "VIEW") return AutoSemantic::View;
    if (s == "PROJECTION" || s == "PROJ") return AutoSemantic::Projection;
    if (s == "WORLDVIEW") return AutoSemantic::WorldView;
    if (s == "VIEWPROJECTION" || s == "VIEWPROJ") return AutoSemantic::ViewProjection;
    if (s == "WORLDVIEWPROJECTION" || s == "WORLDVIEWPROJ" || s == "WVP") return AutoSemantic::WorldViewProjection;
    return std::nullopt;
}

bool isMatrixSemantic(AutoSemantic s) { return s <= AutoSemantic::WorldViewProjection || s == AutoSemantic::ParaboloidBasis; }

}  // namespace

std::optional<SemanticBinding> parseSemantic(std::string_view semantic) {
    const std::string s = upper(semantic);
    if (s.empty()) return std::nullopt;
    if (s == "CAMERAPOSITION" || s == "VIEWPOSITION" || s == "EYEPOSITION") return SemanticBinding{AutoSemantic::CameraPosition};
    if (s == "TIME") return SemanticBinding{AutoSemantic::Time};
    if (s == "VIEWPORTSIZE" || s == "VIEWPORTPIXELSIZE") return SemanticBinding{AutoSemantic::ViewportSize};
    if (s == "PARABOLOIDBASIS") return SemanticBinding{AutoSemantic::ParaboloidBasis};
    if (auto b = matrixBase(s)) return SemanticBinding{*b, MatrixVariant::Plain};
    // Longest suffix first: INVERSETRANSPOSE before TRANSPOSE before T, IT before I/T.
    static const std::pair<const char*, MatrixVariant> suffixes[] = {
        {"INVERSETRANSPOSE", MatrixVariant::InverseTranspose}, {"TRANSPOSE", MatrixVariant::Transpose},
        {"INVERSE", MatrixVariant::Inverse}, {"IT", MatrixVariant::InverseTranspose},
        {"I", MatrixVariant::Inverse}, {"T", MatrixVariant::Transpose}};
    for (const auto& [suffix, variant] : suffixes) {
        const std::string_view suf(suffix);
        if (s.size() > suf.size() && s.compare(s.size() - suf.size(), suf.size(), suf) == 0)
            if (auto b = matrixBase(s.substr(0, s.size() - suf.size()))) return SemanticBinding{*b, variant};
    }
    return std::nullopt;
}

std::optional<SemanticBinding> findSemanticBinding(const ParameterDesc& p) {
    std::optional<SemanticBinding> b = parseSemantic(p.semantic);
    if (!b && equalsIgnoreCase(p.name, "ParaboloidBasis")) b = SemanticBinding{AutoSemantic::ParaboloidBasis};
    if (!b) return std::nullopt;
    const ValueType& t = p.type;
    if (t.arraySize != 0 || (t.base != BaseType::Float && t.base != BaseType::Half)) return std::nullopt;
    if (isMatrixSemantic(b->semantic)) {
        if (!t.isMatrix() || t.rows > 4 || t.columns > 4 || t.rows < 3 || t.columns < 3) return std::nullopt;
    } else if (b->semantic == AutoSemantic::CameraPosition) {
        if (t.isMatrix() || t.columns < 3) return std::nullopt;
    } else if (b->semantic == AutoSemantic::Time) {
        if (t.isMatrix()) return std::nullopt;
    } else if (b->semantic == AutoSemantic::ViewportSize) {
        if (t.isMatrix() || t.columns < 2) return std::nullopt;
    }
    return b;
}

std::vector<float> semanticValue(SemanticBinding b, const ValueType& t, const FrameContext& f, glm::uvec2 viewport) {
    std::vector<float> out(t.componentCount(), 0.0f);
    if (isMatrixSemantic(b.semantic)) {
        glm::mat4 m(1.0f);
        switch (b.semantic) {
            case AutoSemantic::World: m = f.world; break;
            case AutoSemantic::View: m = f.view; break;
            case AutoSemantic::Projection: m = f.projection; break;
            case AutoSemantic::WorldView: m = f.view * f.world; break;
            case AutoSemantic::ViewProjection: m = f.projection * f.view; break;
            case AutoSemantic::WorldViewProjection: m = f.projection * f.view * f.world; break;
            case AutoSemantic::ParaboloidBasis: m = glm::inverse(f.reflectorTransform); break;
            default: break;
        }
        switch (b.variant) {
            case MatrixVariant::Plain: break;
            case MatrixVariant::Inverse: m = glm::inverse(m); break;
            case MatrixVariant::Transpose: m = glm::transpose(m); break;
            case MatrixVariant::InverseTranspose: m = glm::transpose(glm::inverse(m)); break;
        }
        // HLSL row r = GLM column r (frame_context.h).
        for (uint32_t r = 0; r < t.rows; ++r)
            for (uint32_t c = 0; c < t.columns; ++c) out[r * t.columns + c] = m[r][c];
        return out;
    }
    switch (b.semantic) {
        case AutoSemantic::CameraPosition: {
            const glm::vec3 p = f.cameraPosition ? *f.cameraPosition : glm::vec3(glm::inverse(f.view)[3]);
            for (uint32_t i = 0; i < 3; ++i) out[i] = p[int(i)];
            if (t.columns > 3) out[3] = 1.0f;
            break;
        }
        case AutoSemantic::Time:
            for (auto& v : out) v = f.time;
            break;
        case AutoSemantic::ViewportSize:
            out[0] = float(viewport.x);
            out[1] = float(viewport.y);
            if (t.columns >= 4) {
                out[2] = viewport.x ? 1.0f / float(viewport.x) : 0.0f;
                out[3] = viewport.y ? 1.0f / float(viewport.y) : 0.0f;
            }
            break;
        default: break;
    }
    return out;
}

}  // namespace fxrt::gl
