// Matrix parameters reach the shader with the layout HLSL gives them, for every layout:
// default (column_major) and explicit column_major / row_major packing, square and
// non-square (float4x3: 4 rows of 3, float3x4: 3 rows of 4) and matrix arrays. Each
// element gets its own value (k/32, neighbours differ) as the effect's default; one pass
// per row returns M[r] as its colour, and one pass returns mul(w, M); the pixels are
// compared with the row and the product computed here from the same numbers (row-major,
// as HLSL writes an initializer), never with fxrt's own layout code.
#include <sstream>

#include "gl_test_support.h"

namespace fxrt::test {
namespace {

struct Matrix {
    std::string declaration;  // the HLSL qualifier and type, e.g. "row_major float4x3"
    std::string name;
    uint8_t rows, columns;
    uint32_t arraySize;  // 0: not an array
    std::vector<double> values;  // row-major, element by element (arrays: one after the other)
};

struct Probe {
    std::string expression;    // a float4 over one matrix
    std::array<double, 4> expected;
    std::string what;
};

std::string vectorOf(const std::vector<double>& v) {
    std::ostringstream s;
    s << "float" << v.size() << "(";
    for (size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
    s << ")";
    return s.str();
}

// Pads an n-component expression to a float4 with zeros.
std::string padded(const std::string& e, uint8_t n) {
    if (n == 4) return e;
    std::string s = "float4(" + e;
    for (int i = n; i < 4; ++i) s += ", 0";
    return s + ")";
}

TEST_F(GlTest, MatrixParametersOfEveryLayoutReachTheShader) {
    std::vector<Matrix> matrices = {
        {"float4x4", "Default44", 4, 4, 0, {}},
        {"column_major float4x4", "Column44", 4, 4, 0, {}},
        {"row_major float4x4", "Row44", 4, 4, 0, {}},
        {"float4x3", "Default43", 4, 3, 0, {}},
        {"float3x4", "Default34", 3, 4, 0, {}},
        {"column_major float4x3", "Column43", 4, 3, 0, {}},
        {"row_major float4x3", "Row43", 4, 3, 0, {}},
        {"row_major float3x4", "Row34", 3, 4, 0, {}},
        {"float4x4", "Array44", 4, 4, 2, {}},
        {"row_major float4x3", "RowArray43", 4, 3, 2, {}},
        {"column_major float3x4", "ColumnArray34", 3, 4, 3, {}},
    };
    uint32_t k = 0;
    for (Matrix& m : matrices)
        for (uint32_t i = 0; i < uint32_t(m.rows) * m.columns * std::max(m.arraySize, 1u); ++i)
            m.values.push_back(double(1 + (k++ % 31)) / 32.0);

    std::vector<Probe> probes;
    for (const Matrix& m : matrices) {
        for (uint32_t a = 0; a < std::max(m.arraySize, 1u); ++a) {
            const std::string ref = m.name + (m.arraySize ? "[" + std::to_string(a) + "]" : "");
            const size_t base = size_t(a) * m.rows * m.columns;
            for (uint8_t r = 0; r < m.rows; ++r) {
                Probe p{padded(ref + "[" + std::to_string(r) + "]", m.columns), {0, 0, 0, 0},
                        m.declaration + " " + ref + " row " + std::to_string(r)};
                for (uint8_t c = 0; c < m.columns; ++c) p.expected[c] = m.values[base + size_t(r) * m.columns + c];
                probes.push_back(p);
            }
            // mul(row vector, M) = sum over rows of w[r] * M[r]: the arithmetic, not only indexing.
            const std::vector<double> w = m.rows == 4 ? std::vector<double>{0.5, 0.25, 0.125, 0.125}
                                                      : std::vector<double>{0.5, 0.25, 0.25};
            Probe p{padded("mul(" + vectorOf(w) + ", " + ref + ")", m.columns), {0, 0, 0, 0},
                    "mul(w, " + m.declaration + " " + ref + ")"};
            for (uint8_t c = 0; c < m.columns; ++c)
                for (uint8_t r = 0; r < m.rows; ++r) p.expected[c] += w[r] * m.values[base + size_t(r) * m.columns + c];
            probes.push_back(p);
        }
    }

    std::ostringstream hlsl;
    for (const Matrix& m : matrices)
        hlsl << m.declaration << " " << m.name << (m.arraySize ? "[" + std::to_string(m.arraySize) + "]" : "") << ";\n";
    hlsl << "float4 VS(float4 pos : POSITION) : POSITION { return pos; }\n";
    for (size_t i = 0; i < probes.size(); ++i)
        hlsl << "float4 PS" << i << "() : COLOR { return " << probes[i].expression << "; }\n";
    EffectBuilder b(hlsl.str());
    for (const Matrix& m : matrices) b.parameter(m.name, floatType(m.rows, m.columns, m.arraySize), "", m.values);
    for (size_t i = 0; i < probes.size(); ++i) {
        PassDesc& pass = b.pass("T" + std::to_string(i), "P", "VS", "PS" + std::to_string(i));
        pass.renderState.cullMode = CullMode::None;
        pass.renderState.zEnable = false;
    }
    auto effect = build(b.desc());
    ASSERT_TRUE(effect);
    ASSERT_EQ(effect->techniqueCount(), probes.size());

    gl::HostTarget host = gl::HostTarget::create(device(), kSize, kSize);
    gl::FrameContext frame;
    frame.target = &host;
    gl::Mesh quad = gl::Mesh::create(device(), cornerQuad());
    for (size_t i = 0; i < probes.size(); ++i) {
        gl::Pass& pass = effect->technique(uint32_t(i)).pass(0);
        ASSERT_TRUE(pass.apply(frame)) << probes[i].what;
        ASSERT_TRUE(pass.draw(quad)) << probes[i].what;
        const Rgba p = pixel(host.readRgba8(), kSize, kSize / 2, kSize / 2);
        const int got[4] = {p.r, p.g, p.b, p.a};
        std::ostringstream expected;
        for (int c = 0; c < 4; ++c) expected << (c ? "," : "(") << int(probes[i].expected[c] * 255.0 + 0.5);
        expected << ")";
        for (int c = 0; c < 4; ++c)
            EXPECT_NEAR(got[c], probes[i].expected[c] * 255.0, 1.5)
                << probes[i].what << " (" << probes[i].expression << "): component " << c << " expected "
                << expected.str() << ", got " << str(p);
    }
}

}  // namespace
}  // namespace fxrt::test
