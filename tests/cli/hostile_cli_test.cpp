// Hostile inputs and outputs through the CLI, one minimal input per class (label gl): what
// each gets is in the README's table of bad inputs. None may crash, hang, read outside the
// sandbox or destroy a file it did not create.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/types.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_process.h"

namespace fs = std::filesystem;

namespace {

std::string describe(const ProcessResult& r) {
    return "exit " + std::to_string(r.exitCode) + " signal " + std::to_string(r.signal) + "\nstdout:\n" + r.out +
           "\nstderr:\n" + r.err;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// A textured effect whose texture file is `file` (relative to the effect).
std::string texturedEffect(const std::string& file, const std::string& kind = "2D") {
    return "texture T < string ResourceName = \"" + file + "\"; string ResourceType = \"" + kind + "\"; >;\n" +
           std::string(kind == "Cube" ? "samplerCUBE" : "sampler2D") + " S = sampler_state { Texture = <T>; };\n" +
           "float4 VS(float4 p : POSITION) : POSITION { return float4(p.xy, 0.5, 1); }\n" +
           "float4 PS() : COLOR0 { return " + (kind == "Cube" ? "texCUBE(S, float3(1, 0, 0))" : "tex2D(S, float2(0.5, 0.5))") +
           "; }\n" +
           "technique X { pass P { CullMode = None; VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }\n";
}

class Hostile : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_dir = fs::path(FXRT_BINARY_DIR) / "test-output" / "hostile" / info->name();
        fs::remove_all(m_dir);
        fs::create_directories(m_dir / "fx");
    }
    fs::path write(const std::string& name, const std::string& text) {
        const fs::path p = m_dir / name;
        fs::create_directories(p.parent_path());
        std::ofstream(p, std::ios::binary) << text;
        return p;
    }
    ProcessResult render(const fs::path& effect, const fs::path& out, std::vector<std::string> extra = {}) {
        std::vector<std::string> args = {"render", effect.string(), "--scene", "fullscreen", "--size", "8x8",
                                         "--timed-frames", "0", "-o", out.string()};
        args.insert(args.end(), extra.begin(), extra.end());
        return runFxrt(args);
    }
    fs::path m_dir;
};

const std::string kEffect = "#include \"inc/common.fxh\"\n"
                            "float4 VS(float4 p : POSITION) : POSITION { return float4(p.xy, 0.5, 1); }\n"
                            "float4 PS() : COLOR0 { return Tint; }\n"
                            "technique X { pass P { CullMode = None; VertexShader = compile vs_3_0 VS(); "
                            "PixelShader = compile ps_3_0 PS(); } }\n";

}  // namespace

TEST_F(Hostile, OutputsNeverOverwriteTheirInputs) {
    const fs::path effect = write("fx/e.fx", kEffect);
    const fs::path include = write("fx/inc/common.fxh", "float4 Tint = {1, 0, 0, 1};\n");
    for (const fs::path& target : {effect, include, m_dir / "fx" / "." / "e.fx"}) {
        ProcessResult r = render(effect, target);
        EXPECT_EQ(r.exitCode, 1) << describe(r);
        EXPECT_NE(r.err.find("is an input of this command"), std::string::npos) << describe(r);
    }
    EXPECT_EQ(slurp(effect), kEffect);
    EXPECT_EQ(slurp(include), "float4 Tint = {1, 0, 0, 1};\n");
    ProcessResult c = runFxrt({"convert", effect.string(), "-o", include.string(), "--force"});
    EXPECT_EQ(c.exitCode, 1) << describe(c);
    EXPECT_EQ(slurp(include), "float4 Tint = {1, 0, 0, 1};\n");
}

TEST_F(Hostile, OutputsNeverReplaceWhatIsNotARegularFile) {
    const fs::path effect = write("fx/e.fx", kEffect);
    write("fx/inc/common.fxh", "float4 Tint = {1, 0, 0, 1};\n");
    const fs::path target = write("kept.txt", "mine\n");
    fs::create_symlink(target, m_dir / "link.png");
    ASSERT_EQ(::mkfifo((m_dir / "fifo.png").c_str(), 0600), 0);
    for (const fs::path& out : {m_dir / "link.png", m_dir / "fifo.png", fs::path("/dev/null")}) {
        ProcessResult r = render(effect, out);
        EXPECT_EQ(r.exitCode, 1) << out << "\n" << describe(r);
    }
    EXPECT_TRUE(fs::is_symlink(m_dir / "link.png"));
    EXPECT_EQ(slurp(target), "mine\n");
    EXPECT_TRUE(fs::is_fifo(m_dir / "fifo.png"));
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST_F(Hostile, SizesThatOverflowAreUsageErrors) {
    const fs::path effect = write("fx/e.fx", kEffect);
    ProcessResult r = runFxrt({"render", effect.string(), "--size", "4294967297x16", "-o", (m_dir / "o.png").string()});
    EXPECT_EQ(r.exitCode, 2) << describe(r);
    const fs::path big = write("fx/big.fx", "texture T : RENDERCOLORTARGET < int2 Dimensions = {4294967300, 4}; >;\n");
    ProcessResult b = runFxrt({"check", big.string()});
    EXPECT_EQ(b.exitCode, 1) << describe(b);
    EXPECT_NE(b.err.find("is 4294967300x4; each side must be a whole number 1..16384"), std::string::npos) << describe(b);
}

// Image headers are checked before anything is decoded; only regular files are read.
TEST_F(Hostile, TextureFilesAreBoundedAndNeverBlock) {
    // A PNG whose header declares 20000 x 20000 (no pixel data needed to be refused).
    const std::string png("\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0N \0\0N \x08\x00\0\0\0\0\0\0\0\0\0\0\0\0IEND\xae\x42\x60\x82", 45);
    write("fx/huge.png", png);
    // An 18-byte TGA header declaring 16384 x 16384 with no pixel data (stb would pad it).
    const std::string tga("\0\0\x02\0\0\0\0\0\0\0\0\0\0\x40\0\x40\x20\x08", 18);
    write("fx/tiny.tga", tga);
    ASSERT_EQ(::mkfifo((m_dir / "fx" / "fifo.png").c_str(), 0600), 0);
    const struct {
        const char* file;
        const char* says;
    } cases[] = {
        {"huge.png", "is 20000x20000; the limit is 16384 pixels a side"},
        {"tiny.tga", "is 16384x16384: more than the limit of 67108864 texels"},
        {"fifo.png", "is not a regular file"},
    };
    for (const auto& c : cases) {
        const fs::path effect = write(std::string("fx/") + c.file + ".fx", texturedEffect(c.file));
        ProcessResult r = render(effect, m_dir / (std::string(c.file) + ".out.png"));
        EXPECT_EQ(r.exitCode, 1) << c.file << "\n" << describe(r);
        EXPECT_NE(r.err.find(c.says), std::string::npos) << c.file << "\n" << describe(r);
        EXPECT_NE(r.err.find("drawn with the error texture"), std::string::npos) << describe(r);
    }
    // Accepted on request: the image shows the error texture, exit 0.
    ProcessResult allowed = render(m_dir / "fx" / "huge.png.fx", m_dir / "allowed.png", {"--allow-missing-textures"});
    EXPECT_EQ(allowed.exitCode, 0) << describe(allowed);
}

TEST_F(Hostile, CubeFaceFilesGoThroughTheSandbox) {
    // A real image outside the effect's folder, reached through a face file that is a link.
    const fs::path outside = m_dir / "outside";
    fs::create_directories(outside);
    const fs::path plain = write("fx/plain.fx", kEffect);
    write("fx/inc/common.fxh", "float4 Tint = {1, 0, 0, 1};\n");
    ASSERT_EQ(render(plain, outside / "secret.png").exitCode, 0);
    for (const char* face : {"posx", "negx", "posy", "negy", "posz", "negz"})
        fs::create_symlink(outside / "secret.png", m_dir / "fx" / (std::string("sky_") + face + ".png"));
    const fs::path effect = write("fx/cube.fx", texturedEffect("sky.png", "Cube"));
    ProcessResult r = runFxrt({"render", effect.string(), "--root", (m_dir / "fx").string(), "--scene", "fullscreen",
                               "--size", "8x8", "--timed-frames", "0", "-o", (m_dir / "cube.png").string()});
    EXPECT_EQ(r.exitCode, 1) << describe(r);
    EXPECT_NE(r.err.find("is outside the sandbox root"), std::string::npos) << describe(r);
}

TEST_F(Hostile, ViewportSizedTargetsCountAgainstTheBudget) {
    const fs::path effect = write(
        "fx/vp.fx",
        "texture RT : RENDERCOLORTARGET < float2 ViewportRatio = {1, 1}; int ArraySize = 2048; string Format = \"A32B32G32R32F\"; >;\n"
        "float4 VS(float4 p : POSITION) : POSITION { return p; }\nfloat4 PS() : COLOR0 { return 1; }\n"
        "technique T { pass P < string Script = \"RenderColorTarget0=RT; Draw=Geometry;\"; > { CullMode = None;\n"
        "  VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }\n");
    ProcessResult r = runFxrt({"render", effect.string(), "--size", "256x256", "-o", (m_dir / "vp.png").string()});
    EXPECT_EQ(r.exitCode, 1) << describe(r);
    EXPECT_NE(r.err.find("render targets need 2147483648 bytes at a 256x256 viewport"), std::string::npos) << describe(r);
}

TEST_F(Hostile, ManifestGoldensStayInTheManifestsFolderAndNeverReplaceInputs) {
    write("fx/e.fx", kEffect);
    write("fx/inc/common.fxh", "float4 Tint = {1, 0, 0, 1};\n");
    const std::string effect = (m_dir / "fx" / "e.fx").string();
    const auto manifest = [&](const std::string& golden, const std::string& extra = "") {
        return write("fx/m.json", "{\"cases\": [{\"name\": \"c\", \"effect\": \"e.fx\", \"scene\": \"fullscreen\", "
                                  "\"size\": [8, 8], \"golden\": \"" + golden + "\"" + extra + "}]}");
    };
    for (const std::string golden : {"../escape.png", "/tmp/abs.png"}) {
        ProcessResult r = runFxrt({"test", manifest(golden).string(), "--update-goldens", "--out", (m_dir / "out").string()});
        EXPECT_EQ(r.exitCode, 1) << golden << "\n" << describe(r);
        EXPECT_NE(r.err.find("is outside the manifest's folder"), std::string::npos) << describe(r);
    }
    ProcessResult self = runFxrt({"test", manifest("e.fx").string(), "--update-goldens", "--out", (m_dir / "out").string()});
    EXPECT_EQ(self.exitCode, 1) << describe(self);
    EXPECT_EQ(slurp(effect), kEffect);
    ProcessResult inc = runFxrt({"test", manifest("inc/common.fxh").string(), "--update-goldens", "--out", (m_dir / "out").string()});
    EXPECT_EQ(inc.exitCode, 1) << describe(inc);
    EXPECT_EQ(slurp(m_dir / "fx" / "inc" / "common.fxh"), "float4 Tint = {1, 0, 0, 1};\n");
    // A golden that is where the actual image goes would always pass: refused.
    ProcessResult actual = runFxrt({"test", manifest("out/c.actual.png").string(), "--out", (m_dir / "fx" / "out").string()});
    EXPECT_EQ(actual.exitCode, 1) << describe(actual);
    EXPECT_NE(actual.out.find("is where the actual image goes"), std::string::npos) << describe(actual);
}

TEST_F(Hostile, AMissingTextureFailsATestCaseAndWritesNoGolden) {
    write("fx/t.fx", texturedEffect("missing.png"));
    const fs::path m = write("fx/m.json", "{\"cases\": [{\"name\": \"t\", \"effect\": \"t.fx\", \"scene\": \"fullscreen\", "
                                          "\"size\": [8, 8], \"golden\": \"t.png\"}]}");
    ProcessResult update = runFxrt({"test", m.string(), "--update-goldens", "--out", (m_dir / "out").string()});
    EXPECT_EQ(update.exitCode, 1) << describe(update);
    EXPECT_FALSE(fs::exists(m_dir / "fx" / "t.png")) << "a golden of the error texture was written";
    const fs::path allowed = write("fx/a.json", "{\"cases\": [{\"name\": \"t\", \"effect\": \"t.fx\", \"scene\": \"fullscreen\", "
                                                "\"size\": [8, 8], \"golden\": \"t.png\", \"allowMissingTextures\": true}]}");
    ProcessResult ok = runFxrt({"test", allowed.string(), "--update-goldens", "--out", (m_dir / "out").string()});
    EXPECT_EQ(ok.exitCode, 0) << describe(ok);
}

TEST_F(Hostile, CompileOutputNamesNeverCollide) {
    const fs::path effect = write("fx/n.json", R"({"hlsl": ["float4 VS(float4 p : POSITION) : POSITION { return p; }", "float4 PS() : COLOR0 { return 1; }"],
 "techniques": [
  {"name": "a b", "passes": [{"name": "p", "shaders": {"Vertex": {"entry": "VS", "profile": "vs_3_0"}, "Pixel": {"entry": "PS", "profile": "ps_3_0"}}}]},
  {"name": "a_b", "passes": [{"name": "p", "shaders": {"Vertex": {"entry": "VS", "profile": "vs_3_0"}, "Pixel": {"entry": "PS", "profile": "ps_3_0"}}}]}]})");
    ProcessResult r = runFxrt({"compile", effect.string(), "--out", (m_dir / "out").string()});
    ASSERT_EQ(r.exitCode, 0) << describe(r);
    EXPECT_TRUE(fs::exists(m_dir / "out" / "a_b.p.vertex.glsl"));
    EXPECT_TRUE(fs::exists(m_dir / "out" / "a_b.p-2.vertex.glsl")) << describe(r);
}
