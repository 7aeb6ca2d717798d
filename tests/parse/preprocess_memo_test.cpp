// Incremental preprocessing (parse/preprocess_memo.h): whatever an edit is, preprocessing
// through a PreprocessMemo gives exactly the tokens (text, kind, file, line, column) and
// files that a full Boost.Wave run gives — and the cheap path is really taken for edits of
// plain shader code.
#include "fxrt/parse/preprocess_memo.h"

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <fmt/format.h>

#include "fxrt/parse/preprocessor.h"
#include "parse_test_util.h"

namespace fxrt {
namespace {

namespace fs = std::filesystem;

std::string describe(const Token& t, const PreprocessedSource& s) {
    return fmt::format("'{}' kind {} at {}:{}:{}{}", t.text, int(t.kind), s.files[t.file], t.line, t.column,
                       t.generated ? " (generated)" : "");
}

// Equal token streams, or a message naming the first difference.
std::string difference(const PreprocessedSource& got, const PreprocessedSource& want) {
    if (got.files != want.files) return "the file lists differ";
    size_t n = std::min(got.tokens.size(), want.tokens.size());
    for (size_t i = 0; i < n; ++i) {
        const Token &a = got.tokens[i], &b = want.tokens[i];
        if (a != b)
            return fmt::format("token {}: memo {} but Wave {}", i, describe(a, got), describe(b, want));
    }
    if (got.tokens.size() != want.tokens.size())
        return fmt::format("memo has {} tokens, Wave {}", got.tokens.size(), want.tokens.size());
    return "";
}

// What the preprocessor asks of the file system, each question once in first-asked order
// (as reload's RecordingFileSystem keeps it: a memo that falls back asks twice).
class CountingFileSystem final : public FileSystem {
public:
    explicit CountingFileSystem(FileSystem& inner) : inner_(inner) {}
    std::optional<std::string> readFile(const std::string& path) override {
        note("read " + path);
        return inner_.readFile(path);
    }
    bool exists(const std::string& path) override {
        note("exists " + path);
        return inner_.exists(path);
    }
    std::string log;

private:
    void note(const std::string& line) {
        if (log.find(line + "\n") == std::string::npos) log += line + "\n";
    }

private:
    FileSystem& inner_;
};

struct Workspace {
    MemoryFileSystem files;
    PreprocessMemo memo;
    std::string mainPath;

    // Preprocesses through the memo and through a fresh full run; both must agree.
    // Returns whether the full run was clean (no diagnostics).
    bool expectSameAsFullRun(const std::string& what) {
        auto text = files.readFile(mainPath);
        EXPECT_TRUE(text);
        if (!text) return false;
        CountingFileSystem viaMemo(files), viaWave(files);
        LoadOptions memoOptions, waveOptions;
        memoOptions.fileSystem = &viaMemo;
        memoOptions.preprocessMemo = &memo;
        waveOptions.fileSystem = &viaWave;
        Diagnostics memoDiagnostics, waveDiagnostics;
        const uint64_t splicedBefore = memo.stats().incrementalRuns;
        PreprocessedSource got = preprocess(*text, mainPath, memoOptions, memoDiagnostics);
        PreprocessedSource want = preprocess(*text, mainPath, waveOptions, waveDiagnostics);
        EXPECT_EQ(formatGcc(memoDiagnostics), formatGcc(waveDiagnostics)) << what;
        EXPECT_EQ(difference(got, want), "") << what << "\n(full-run reason: " << memo.stats().lastFullRunReason << ")";
        // Include reads and probes, in order: what a reloader watches. (A memo that falls back
        // has asked about every earlier include first; watching those too is harmless.)
        if (memo.stats().incrementalRuns != splicedBefore) EXPECT_EQ(viaMemo.log, viaWave.log) << what;
        return waveDiagnostics.items().empty();
    }
};

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The shipped effects and their includes, at the paths the effects use.
void addShippedEffects(MemoryFileSystem& files) {
    fs::path root = fs::path(FXRT_SOURCE_DIR) / "effects";
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        if (!entry.is_regular_file()) continue;
        std::string ext = entry.path().extension().string();
        if (ext == ".fx" || ext == ".fxh") files.set("effects/" + fs::relative(entry.path(), root).generic_string(), readText(entry.path()));
    }
}

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    size_t at = 0;
    while (at < text.size()) {
        size_t nl = text.find('\n', at);
        if (nl == std::string::npos) nl = text.size() - 1;
        lines.push_back(text.substr(at, nl + 1 - at));
        at = nl + 1;
    }
    return lines;
}

std::string joinLines(const std::vector<std::string>& lines) {
    std::string s;
    for (const auto& l : lines) s += l;
    return s;
}

// One random edit of the kind people make (and a few they should not): numbers changed,
// lines of code or comments added, lines deleted or duplicated, directives and macro uses
// added, comments opened.
std::string randomEdit(const std::string& text, std::mt19937& rng, std::string& what) {
    std::vector<std::string> lines = splitLines(text);
    if (lines.empty()) lines.push_back("\n");
    std::uniform_int_distribution<size_t> pick(0, lines.size() - 1);
    size_t at = pick(rng);
    static const char* inserted[] = {
        "    float fxrtEdit = 0.5;\n", "// a comment the author added\n", "\n", "    x = x * 1.0001h;\n",
        "float4 fxrtEditColor = float4(1, 0.5, 0.25, 1);\n", "#define FXRT_EDIT 1\n", "    PARABOLOID_SIZE;\n",
        "/* an opened comment\n", "*/\n", "#if 0\n", "#endif\n", "    s = \"text\";\n", "  return 0.25f ;\n",
    };
    switch (std::uniform_int_distribution<int>(0, 5)(rng)) {
    case 0: {  // change a digit on a line
        std::string& line = lines[at];
        size_t digit = line.find_first_of("0123456789");
        if (digit == std::string::npos) {
            line.insert(0, " ");
            what = fmt::format("indent line {}", at + 1);
        } else {
            line[digit] = char('0' + (line[digit] - '0' + 3) % 10);
            what = fmt::format("digit changed on line {}", at + 1);
        }
        break;
    }
    case 1:
    case 2: {
        const char* line = inserted[std::uniform_int_distribution<size_t>(0, std::size(inserted) - 1)(rng)];
        lines.insert(lines.begin() + at, line);
        what = fmt::format("inserted before line {}: {}", at + 1, line);
        break;
    }
    case 3:
        what = fmt::format("deleted line {}: {}", at + 1, lines[at]);
        lines.erase(lines.begin() + at);
        break;
    case 4:
        what = fmt::format("duplicated line {}: {}", at + 1, lines[at]);
        lines.insert(lines.begin() + at, lines[at]);
        break;
    default: {  // a word inside a line replaced by another word of the file
        std::string& line = lines[at];
        size_t space = line.find(' ', line.size() / 2);
        if (space == std::string::npos) space = line.size() - 1;
        line.insert(space, " saturate");
        what = fmt::format("word added on line {}", at + 1);
        break;
    }
    }
    return joinLines(lines);
}

TEST(PreprocessMemo, RandomEditsOfTheShippedEffectsGiveWhatAFullRunGives) {
    const std::vector<std::string> effects = {"effects/dual_paraboloid_environment_map.fx", "effects/cube_environment_map.fx",
                                              "effects/sphere_environment_map.fx", "effects/basic_lit.fx"};
    std::mt19937 rng(20261214);
    uint64_t incremental = 0, total = 0;
    for (const auto& effect : effects) {
        Workspace w;
        addShippedEffects(w.files);
        w.mainPath = effect;
        w.expectSameAsFullRun(effect + ": first run");
        const std::vector<std::string> editable = {effect, "effects/include/fxrt_common.fxh",
                                                   "effects/include/environment_probe.fxh"};
        // Edits pile up: each one is made to the text the previous ones left.
        for (int i = 0; i < 60; ++i) {
            const std::string& file = editable[std::uniform_int_distribution<size_t>(0, 3)(rng) == 0 ? 1 + i % 2 : 0];
            std::string what;
            const std::string original = *w.files.readFile(file);
            w.files.set(file, randomEdit(original, rng, what));
            uint64_t before = w.memo.stats().incrementalRuns;
            bool clean = w.expectSameAsFullRun(fmt::format("{} edit {} of {}: {}", effect, i, file, what));
            incremental += w.memo.stats().incrementalRuns - before;
            ++total;
            if (!clean) {  // the author sees the error and undoes the edit
                w.files.set(file, original);
                w.expectSameAsFullRun(fmt::format("{} edit {} of {} undone: {}", effect, i, file, what));
            }
            if (HasFailure()) return;
        }
    }
    // Most of these edits are plain code: if none were spliced the memo would be dead weight.
    EXPECT_GT(incremental, total / 3) << incremental << " of " << total << " edits spliced";
}

TEST(PreprocessMemo, AnEditOfAShaderConstantIsSplicedAndMovesNothingElse) {
    Workspace w;
    addShippedEffects(w.files);
    w.mainPath = "effects/dual_paraboloid_environment_map.fx";
    w.expectSameAsFullRun("first run");
    EXPECT_EQ(w.memo.stats().fullRuns, 1u);
    std::string text = *w.files.readFile(w.mainPath);
    size_t at = text.find("return");
    ASSERT_NE(at, std::string::npos);
    w.files.set(w.mainPath, text.substr(0, at) + "float fxrtEdit = 2.0;\n    " + text.substr(at));
    w.expectSameAsFullRun("a line of code added");
    EXPECT_EQ(w.memo.stats().incrementalRuns, 1u) << w.memo.stats().lastFullRunReason;
    w.files.set(w.mainPath, text);
    w.expectSameAsFullRun("the line taken out again");
    EXPECT_EQ(w.memo.stats().incrementalRuns, 2u) << w.memo.stats().lastFullRunReason;
    w.expectSameAsFullRun("nothing changed");
    EXPECT_EQ(w.memo.stats().incrementalRuns, 3u);
    EXPECT_EQ(w.memo.stats().fullRuns, 1u);
}

// Each of these needs Wave's whole view; the memo must notice and run it.
TEST(PreprocessMemo, EditsThatChangeMeaningElsewhereRunWaveAgain) {
    struct Case {
        const char* name;
        std::string before, after;
    };
    const std::string head = "#define SCALE 2.0\n#define TWICE(x) (x) + (x)\nfloat a = 1.0;\n";
    const std::vector<Case> cases = {
        {"a macro name used", head + "float b = 1.0;\n", head + "float b = SCALE;\n"},
        {"inside a macro call's arguments", head + "float c = TWICE(1.0\n, 2.0\n\n);\n",
         head + "float c = TWICE(1.0\n, 2.0\n 3.0\n);\n"},
        {"a directive added", head + "float d;\n", head + "#define d e\nfloat d;\n"},
        {"inside #if 0", head + "#if 0\nfloat e;\n#endif\nfloat f;\n", head + "#if 0\nfloat e2;\n#endif\nfloat f;\n"},
        {"inside a block comment", head + "/*\nnot code\n*/\nfloat g;\n", head + "/*\nnot code at all\n*/\nfloat g;\n"},
        {"a comment opened", head + "float h;\nfloat i;\n", head + "float h; /*\nfloat i; */\n"},
        {"__LINE__ with lines moved", head + "float j = __LINE__;\nfloat k;\n", head + "\nfloat j = __LINE__;\nfloat k;\n"},
        {"a function-like macro name before a new (", head + "float l = TWICE\n;\n", head + "float l = TWICE\n(3.0);\n"},
        {"a lone carriage return ends a line for Wave", head + "float m;\r\rfloat n;\nfloat o;\n",
         head + "float m;\r\rfloat n;\nfloat o2;\n"},
        {"a NUL character", head + "float p;\nfloat q;\n" + std::string(1, '\0') + "float r;\n",
         head + "float p;\nfloat q;\n" + std::string(1, '\0') + "float r;\nfloat s;\n"},
    };
    for (const auto& c : cases) {
        Workspace w;
        w.mainPath = "fx/main.fx";
        w.files.set(w.mainPath, c.before);
        w.expectSameAsFullRun(std::string(c.name) + ": before");
        w.files.set(w.mainPath, c.after);
        w.expectSameAsFullRun(std::string(c.name) + ": after");
    }
}

// Inputs fuzz_preprocess_memo found (tests/fixtures/memo/): the saved text, a line "@@@@",
// then the next save.
TEST(PreprocessMemo, FuzzFindingsGiveWhatAFullRunGives) {
    fs::path dir = fs::path(FXRT_SOURCE_DIR) / "tests/fixtures/memo";
    size_t count = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        std::string text = readText(entry.path());
        size_t split = text.find("\n@@@@\n");
        ASSERT_NE(split, std::string::npos) << entry.path() << " has no @@@@ line";
        Workspace w;
        w.mainPath = "fx/main.fx";
        w.files.set(w.mainPath, text.substr(0, split + 1));
        w.expectSameAsFullRun(entry.path().string() + ": saved");
        w.files.set(w.mainPath, text.substr(split + 6));
        w.expectSameAsFullRun(entry.path().string() + ": next save");
        ++count;
    }
    EXPECT_GT(count, 0u);
}

TEST(PreprocessMemo, AnIncludeEditIsSplicedAndReadsStayTheSame) {
    Workspace w;
    w.mainPath = "fx/main.fx";
    w.files.set("fx/common.fxh", "#pragma once\nfloat4 tint = float4(1, 1, 1, 1);\nfloat gain;\n");
    w.files.set(w.mainPath, "#include \"common.fxh\"\n#include \"common.fxh\"\nfloat4 PS() : COLOR { return tint * gain; }\n");
    w.expectSameAsFullRun("first run");
    w.files.set("fx/common.fxh", "#pragma once\nfloat4 tint = float4(1, 0.5, 1, 1);\n\nfloat gain;\n");
    w.expectSameAsFullRun("an include edited");
    // Included twice (the second time skipped by #pragma once): only Wave knows.
    EXPECT_EQ(w.memo.stats().incrementalRuns, 0u);
    EXPECT_EQ(w.memo.stats().lastFullRunReason, "the edited file is included more than once");

    w.files.set(w.mainPath, "#include \"common.fxh\"\nfloat4 PS() : COLOR { return tint * gain; }\n");
    w.expectSameAsFullRun("included once");
    w.files.set("fx/common.fxh", "#pragma once\nfloat4 tint = float4(0, 0.5, 1, 1);\n\nfloat gain;\n");
    w.expectSameAsFullRun("an include edited again");
    EXPECT_EQ(w.memo.stats().incrementalRuns, 1u) << w.memo.stats().lastFullRunReason;
}

TEST(PreprocessMemo, ADefineOptionOrAnotherEffectIsAFullRun) {
    Workspace w;
    w.mainPath = "fx/main.fx";
    w.files.set(w.mainPath, "float a = 1.0;\n");
    w.expectSameAsFullRun("first run");
    LoadOptions options;
    options.fileSystem = &w.files;
    options.preprocessMemo = &w.memo;
    options.defines = {"QUALITY=2"};
    Diagnostics d;
    preprocess("float a = 1.0;\n", w.mainPath, options, d);
    EXPECT_EQ(w.memo.stats().lastFullRunReason, "another effect or other options");
    EXPECT_EQ(w.memo.stats().fullRuns, 2u);
}

}  // namespace
}  // namespace fxrt
