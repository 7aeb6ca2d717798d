// glslang driver: the only file that includes glslang headers.
#include "fxrt/compile/hlsl_frontend.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <algorithm>
#include <cctype>
#include <mutex>
#include <regex>

namespace fxrt::detail {
namespace {

EShLanguage toLanguage(ShaderStage stage) {
    switch (stage) {
        case ShaderStage::Vertex: return EShLangVertex;
        case ShaderStage::Pixel: return EShLangFragment;
        case ShaderStage::Geometry: return EShLangGeometry;
        case ShaderStage::Hull: return EShLangTessControl;
        case ShaderStage::Domain: return EShLangTessEvaluation;
        case ShaderStage::Compute: return EShLangCompute;
    }
    return EShLangVertex;
}

bool isWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// 1-based column of `token` in `text` (whole word for identifiers), 0 when absent.
uint32_t findColumn(const std::string& text, const std::string& token) {
    if (token.empty()) return 0;
    bool word = isWordChar(token.front()) && isWordChar(token.back());
    for (size_t pos = text.find(token); pos != std::string::npos; pos = text.find(token, pos + 1)) {
        if (word && ((pos > 0 && isWordChar(text[pos - 1])) ||
                     (pos + token.size() < text.size() && isWordChar(text[pos + token.size()]))))
            continue;
        return static_cast<uint32_t>(pos + 1);
    }
    return 0;
}

uint32_t firstNonBlank(const std::string& text) {
    size_t k = text.find_first_not_of(" \t");
    return k == std::string::npos ? 1 : static_cast<uint32_t>(k + 1);
}

// glslang's info log -> diagnostics. Lines look like
//   ERROR: dir/a.fx:3: 'undeclared' : unknown variable
//   dir/a.fx(3): error at column 27, HLSL parsing failed.
//   ERROR: 1 compilation errors.  No code generated.
void parseLog(const std::string& log, const SourceLines& lines, const SourceLocation& fallback, Diagnostics& out) {
    static const std::regex located(R"(^(.+?):(\d+): (.*)$)");
    static const std::regex column(R"(^(.+)\((\d+)\): error at column (\d+), .*$)");
    static const std::regex noise(R"(^\d+ compilation errors?\..*|^Linking \w+ stage: *$)");
    std::vector<Diagnostic> items;
    std::vector<bool> columnFromToken;
    size_t pos = 0;
    while (pos < log.size()) {
        size_t end = log.find('\n', pos);
        if (end == std::string::npos) end = log.size();
        std::string line = log.substr(pos, end - pos);
        pos = end + 1;
        while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
        if (line.empty()) continue;
        std::smatch m;
        if (std::regex_match(line, m, column)) {
            // The parse-failure column belongs to the message just before it.
            if (!items.empty() && !columnFromToken.back() && items.back().location.file == m[1].str() &&
                items.back().location.line == std::stoul(m[2].str()))
                items.back().location.column = static_cast<uint32_t>(std::stoul(m[3].str()));
            continue;
        }
        Severity severity;
        std::string rest;
        if (line.rfind("ERROR: ", 0) == 0) { severity = Severity::Error; rest = line.substr(7); }
        else if (line.rfind("INTERNAL ERROR: ", 0) == 0) { severity = Severity::Error; rest = line.substr(16); }
        else if (line.rfind("WARNING: ", 0) == 0) { severity = Severity::Warning; rest = line.substr(9); }
        else if (line.rfind("UNIMPLEMENTED: ", 0) == 0) { severity = Severity::Error; rest = line.substr(15); }
        else continue;  // banners and other noise
        if (std::regex_match(rest, noise)) continue;
        Diagnostic d;
        d.severity = severity;
        d.location = fallback;
        std::string message = rest;
        bool fromToken = false;
        if (std::regex_match(rest, m, located)) {
            std::string file = m[1].str();
            uint32_t lineNo = static_cast<uint32_t>(std::stoul(m[2].str()));
            message = m[3].str();
            std::string token;
            bool syntax = false;
            if (message.size() > 1 && message[0] == '\'') {
                size_t close = message.find("' : ");
                if (close != std::string::npos) {
                    token = message.substr(1, close - 1);
                    std::string text = message.substr(close + 4);
                    // "Expected ';'": the token is what is missing, so glslang's own column
                    // (the "error at column" line that follows) is the position to show.
                    syntax = text == "Expected";
                    while (!text.empty() && text.front() == ' ') text.erase(text.begin());
                    message = token.empty() ? text : text + " '" + token + "'";
                }
            }
            // Positions before the first #line are fxrt's generated declarations: the
            // fallback (the pass's shader) is the best place to show them.
            if (const std::vector<std::string>* texts = lines.find(file, lineNo); texts && file != "" && file != "0") {
                d.location = SourceLocation{file, lineNo, 0};
                uint32_t col = 0;
                for (size_t k = 0; k < texts->size() && col == 0 && !syntax; ++k) col = findColumn((*texts)[k], token);
                fromToken = col != 0;
                d.location.column = col != 0 ? col : firstNonBlank(texts->front());
            } else if (file != "0" && !file.empty()) {
                d.location = SourceLocation{file, lineNo, 0};
            }
        }
        // After a parse error glslang stops inside fxrt's #ifdef'd wrapper and complains about it.
        bool cascade = message == "missing #endif" &&
                       std::any_of(items.begin(), items.end(), [](const Diagnostic& x) { return x.severity == Severity::Error; });
        if (cascade) continue;
        d.message = message;
        items.push_back(std::move(d));
        columnFromToken.push_back(fromToken);
    }
    for (auto& d : items) out.add(std::move(d));
}

class GlslangFrontend final : public HlslFrontend {
public:
    void prepare(ShaderStage stage) override {
        static std::once_flag once;
        std::call_once(once, [] { glslang::InitializeProcess(); });
        // Parsing anything builds the stage's built-in symbol table first (shared by every later
        // TShader of the stage); an empty unit has no entry point, which is the error expected here.
        static std::once_flag stages[6];
        std::call_once(stages[static_cast<int>(stage) % 6], [stage] {
            glslang::TShader shader(toLanguage(stage));
            const char* text = "";
            shader.setStrings(&text, 1);
            shader.setEntryPoint("main");
            shader.setEnvInput(glslang::EShSourceHlsl, toLanguage(stage), glslang::EShClientOpenGL, 100);
            shader.setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
            shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
            shader.parse(GetDefaultResources(), 100, false,
                         static_cast<EShMessages>(EShMsgSpvRules | EShMsgReadHlsl | EShMsgEnhanced));
        });
    }

    FrontendResult compile(const FrontendRequest& request, const SourceLines& lines,
                           const SourceLocation& fallback) override {
        prepare(request.stage);
        FrontendResult result;
        EShLanguage language = toLanguage(request.stage);
        glslang::TShader shader(language);
        const char* text = request.source.data();
        int length = static_cast<int>(request.source.size());
        shader.setStringsWithLengths(&text, &length, 1);
        shader.setEntryPoint(request.entryPoint.c_str());
        if (!request.preamble.empty()) shader.setPreamble(request.preamble.c_str());
        shader.setEnvInput(glslang::EShSourceHlsl, language, glslang::EShClientOpenGL, 100);
        shader.setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
        shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
        // Semantics as SPIR-V decorations: varyings are matched by semantic afterwards.
        shader.setEnvTargetHlslFunctionality1();
        shader.setAutoMapLocations(true);
        shader.setAutoMapBindings(true);
        auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgReadHlsl | EShMsgEnhanced |
                                                 (request.dx9Compatible ? int(EShMsgHlslDX9Compatible) : 0));
        bool ok = shader.parse(GetDefaultResources(), 100, false, messages);
        parseLog(shader.getInfoLog(), lines, fallback, result.diagnostics);
        if (!ok) {
            if (!result.diagnostics.hasErrors()) result.diagnostics.error(fallback, "HLSL compilation failed");
            return result;
        }
        glslang::TProgram program;
        program.addShader(&shader);
        ok = program.link(messages);
        parseLog(program.getInfoLog(), lines, fallback, result.diagnostics);
        if (!ok) {
            if (!result.diagnostics.hasErrors()) result.diagnostics.error(fallback, "HLSL link failed");
            return result;
        }
        glslang::SpvOptions options;
        options.validate = false;
        // No SPIRV-Tools optimisation: it strips unused block members, and every stage must
        // declare the same effect-wide block layout.
        options.disableOptimizer = true;
        spv::SpvBuildLogger logger;
        glslang::GlslangToSpv(*program.getIntermediate(language), result.spirv, &logger, &options);
        std::string spvMessages = logger.getAllMessages();
        if (!spvMessages.empty()) result.diagnostics.warning(fallback, "SPIR-V generation: " + spvMessages);
        result.ok = !result.spirv.empty();
        if (!result.ok) result.diagnostics.error(fallback, "SPIR-V generation produced no code");
        return result;
    }
};

}  // namespace

HlslFrontend& glslangFrontend() {
    static GlslangFrontend frontend;
    return frontend;
}

std::string glslangVersionString() {
    glslang::Version v = glslang::GetVersion();
    return "glslang " + std::to_string(v.major) + "." + std::to_string(v.minor) + "." + std::to_string(v.patch) +
           (v.flavor && *v.flavor ? std::string("-") + v.flavor : std::string());
}

}  // namespace fxrt::detail
