// The preprocessing pass: macros, includes through a FileSystem, guards, the sandbox,
// and positions of every token.
#include "fxrt/parse/preprocessor.h"

#include "parse_test_util.h"

namespace fxrt {
namespace {

struct Pre {
    PreprocessedSource source;
    Diagnostics diagnostics;
    std::string words() const {  // all token texts joined by spaces
        std::string out;
        for (const auto& t : source.tokens) out += (out.empty() ? "" : " ") + t.text;
        return out;
    }
};

std::string fmt_name(int i) { return "fx/d" + std::to_string(i) + ".fxh"; }

Pre run(const std::string& text, MemoryFileSystem* fs = nullptr, LoadOptions options = {}) {
    static MemoryFileSystem empty;
    options.fileSystem = fs ? fs : &empty;
    Pre p;
    p.source = preprocess(text, "fx/main.fx", options, p.diagnostics);
    return p;
}

TEST(Preprocessor, ObjectAndFunctionMacrosExpand) {
    Pre p = run("#define N 4\n#define MUL(a, b) ((a) * (b))\nfloat x[N] = MUL(2, N);\n");
    EXPECT_FALSE(p.diagnostics.hasErrors()) << formatGcc(p.diagnostics);
    EXPECT_EQ(p.words(), "float x [ 4 ] = ( ( 2 ) * ( 4 ) ) ;");
}

TEST(Preprocessor, TokenPastingAndStringizing) {
    Pre p = run("#define DECL(n, i) float n##i; string n##Name = #n;\nDECL(Light, 0)\n");
    EXPECT_FALSE(p.diagnostics.hasErrors()) << formatGcc(p.diagnostics);
    EXPECT_EQ(p.words(), "float Light0 ; string LightName = \"Light\" ;");
}

TEST(Preprocessor, MultiLineDefine) {
    Pre p = run("#define BODY(x) \\\n  float x; \\\n  float x##2;\nBODY(a)\nint after;\n");
    EXPECT_FALSE(p.diagnostics.hasErrors()) << formatGcc(p.diagnostics);
    EXPECT_EQ(p.words(), "float a ; float a2 ; int after ;");
    // `after` is on line 5 of the file, right where it was written.
    const Token& after = p.source.tokens[p.source.tokens.size() - 2];
    EXPECT_EQ(after.text, "after");
    EXPECT_EQ(after.line, 5u);
    EXPECT_EQ(after.column, 5u);
}

TEST(Preprocessor, MacroTokensCarryTheCallSite) {
    Pre p = run("#define ONE 1.0f\nfloat y =   ONE;\n");
    ASSERT_EQ(p.source.tokens.size(), 5u);
    const Token& one = p.source.tokens[3];
    EXPECT_EQ(one.text, "1.0f");
    EXPECT_TRUE(one.generated);
    EXPECT_EQ(one.line, 2u);
    EXPECT_EQ(one.column, 13u);  // the call `ONE`, not the #define on line 1
    EXPECT_FALSE(p.source.tokens[4].generated);
    EXPECT_EQ(p.source.tokens[4].column, 16u);
}

TEST(Preprocessor, ConditionalsAndOptionDefines) {
    LoadOptions options;
    options.defines = {"QUALITY=2", "USE_FOG"};
    Pre p = run("#if QUALITY > 1\nint hi;\n#else\nint lo;\n#endif\n#ifdef USE_FOG\nint fog;\n#endif\n#ifdef __cplusplus\nint cpp;\n#endif\n",
                nullptr, options);
    EXPECT_FALSE(p.diagnostics.hasErrors()) << formatGcc(p.diagnostics);
    EXPECT_EQ(p.words(), "int hi ; int fog ;");
}

TEST(Preprocessor, IncludeRelativeToTheIncludingFileThenIncludeDirs) {
    MemoryFileSystem fs;
    fs.set("fx/sub/a.fxh", "#include \"b.fxh\"\nint a;\n");
    fs.set("fx/sub/b.fxh", "int b;\n");
    fs.set("shared/c.fxh", "int c;\n");
    LoadOptions options;
    options.includeDirs = {"shared"};
    Pre p = run("#include \"sub/a.fxh\"\n#include \"c.fxh\"\nint main_;\n", &fs, options);
    EXPECT_FALSE(p.diagnostics.hasErrors()) << formatGcc(p.diagnostics);
    EXPECT_EQ(p.words(), "int b ; int a ; int c ; int main_ ;");
    std::vector<std::string> files = {"fx/main.fx", "fx/sub/a.fxh", "fx/sub/b.fxh", "shared/c.fxh"};
    EXPECT_EQ(p.source.files, files);
    // Tokens of an include point into the include.
    EXPECT_EQ(p.source.files[p.source.tokens[0].file], "fx/sub/b.fxh");
    EXPECT_EQ(p.source.tokens[0].line, 1u);
    EXPECT_EQ(p.source.files[p.source.tokens.back().file], "fx/main.fx");
    EXPECT_EQ(p.source.tokens.back().line, 3u);
}

TEST(Preprocessor, IncludeGuardsAndPragmaOnceIncludeOnce) {
    MemoryFileSystem fs;
    fs.set("fx/g.fxh", "#ifndef G_FXH\n#define G_FXH\nint g;\n#endif\n");
    fs.set("fx/o.fxh", "#pragma once\nint o;\n");
    Pre p = run("#include \"g.fxh\"\n#include \"g.fxh\"\n#include \"o.fxh\"\n#include \"o.fxh\"\n", &fs);
    EXPECT_FALSE(p.diagnostics.hasErrors()) << formatGcc(p.diagnostics);
    EXPECT_EQ(p.words(), "int g ; int o ;");
}

TEST(Preprocessor, GuardedMutualIncludesAreNoCycle) {
    MemoryFileSystem fs;
    fs.set("fx/a.fxh", "#ifndef A\n#define A\n#include \"b.fxh\"\nint a;\n#endif\n");
    fs.set("fx/b.fxh", "#ifndef B\n#define B\n#include \"a.fxh\"\nint b;\n#endif\n");
    Pre p = run("#include \"a.fxh\"\n", &fs);
    EXPECT_FALSE(p.diagnostics.hasErrors()) << formatGcc(p.diagnostics);
    EXPECT_EQ(p.words(), "int b ; int a ;");
}

TEST(Preprocessor, MissingIncludeIsAnErrorAtTheIncludeLine) {
    Pre p = run("int a;\n  #include \"x.fxh\"\n");
    ASSERT_TRUE(p.diagnostics.hasErrors());
    EXPECT_EQ(formatGcc(p.diagnostics.items()[0]), "fx/main.fx:2:3: error: cannot open include file \"x.fxh\"");
}

TEST(Preprocessor, IncludeCycleIsNamed) {
    MemoryFileSystem fs;
    fs.set("fx/a.fxh", "#include \"b.fxh\"\n");
    fs.set("fx/b.fxh", "#include \"a.fxh\"\n");
    Pre p = run("#include \"a.fxh\"\n", &fs);
    ASSERT_TRUE(p.diagnostics.hasErrors());
    std::string message = p.diagnostics.items()[0].message;
    EXPECT_NE(message.find("include cycle: fx/a.fxh -> fx/b.fxh -> fx/a.fxh"), std::string::npos) << message;
    EXPECT_TRUE(p.diagnostics.items()[0].location.known());
}

TEST(Preprocessor, IncludeDepthLimit) {
    MemoryFileSystem fs;
    for (int i = 0; i < 6; ++i) fs.set(fmt_name(i), "#include \"" + fmt_name(i + 1).substr(3) + "\"\n");
    fs.set(fmt_name(6), "int deep;\n");
    LoadOptions options;
    options.limits.maxIncludeDepth = 3;
    Pre p = run("#include \"d0.fxh\"\n", &fs, options);
    ASSERT_TRUE(p.diagnostics.hasErrors());
    EXPECT_NE(p.diagnostics.items()[0].message.find("nested too deeply (limit 3)"), std::string::npos)
        << formatGcc(p.diagnostics);
}

TEST(Preprocessor, SandboxRefusesEscapesAndAbsolutePaths) {
    MemoryFileSystem fs;
    fs.set("secret.fxh", "int secret;\n");
    fs.set("/etc/abs.fxh", "int abs;\n");
    LoadOptions rooted;
    rooted.root = "fx";  // the default root is the current directory, which holds secret.fxh
    Pre escape = run("#include \"../secret.fxh\"\n", &fs, rooted);
    ASSERT_TRUE(escape.diagnostics.hasErrors());
    EXPECT_EQ(formatGcc(escape.diagnostics.items()[0]),
              "fx/main.fx:1:1: error: include file \"../secret.fxh\" is outside the sandbox root and the include "
              "folders (allowPathsOutside is off; --root DIR moves the root)");
    Pre absolute = run("#include \"/etc/abs.fxh\"\n", &fs);
    ASSERT_TRUE(absolute.diagnostics.hasErrors());
    EXPECT_NE(absolute.diagnostics.items()[0].message.find("is absolute"), std::string::npos);

    LoadOptions allow;
    allow.allowPathsOutside = true;
    Pre allowed = run("#include \"../secret.fxh\"\n#include \"/etc/abs.fxh\"\n", &fs, allow);
    EXPECT_FALSE(allowed.diagnostics.hasErrors()) << formatGcc(allowed.diagnostics);
    EXPECT_EQ(allowed.words(), "int secret ; int abs ;");

    // A configured include folder outside the effect's folder is allowed.
    LoadOptions dirs;
    dirs.root = "fx";
    dirs.includeDirs = {"."};
    Pre viaDir = run("#include \"secret.fxh\"\n", &fs, dirs);
    EXPECT_FALSE(viaDir.diagnostics.hasErrors()) << formatGcc(viaDir.diagnostics);
}

TEST(Preprocessor, ErrorDirectiveIsPositioned) {
    Pre p = run("int a;\n#if 1\n#error no way\n#endif\n");
    ASSERT_TRUE(p.diagnostics.hasErrors());
    const Diagnostic& d = p.diagnostics.items()[0];
    EXPECT_EQ(d.location.file, "fx/main.fx");
    EXPECT_EQ(d.location.line, 3u);
    EXPECT_NE(d.message.find("no way"), std::string::npos) << d.message;
}

TEST(Preprocessor, WarningDirectiveKeepsEveryTokenOnce) {
    Pre p = run("int a;\n#warning careful\nint b;\n");
    EXPECT_FALSE(p.diagnostics.hasErrors()) << formatGcc(p.diagnostics);
    ASSERT_EQ(p.diagnostics.warningCount(), 1u) << formatGcc(p.diagnostics);
    EXPECT_EQ(p.diagnostics.items()[0].location.line, 2u);
    EXPECT_EQ(p.diagnostics.items()[0].message, "#warning careful");
    EXPECT_EQ(p.words(), "int a ; int b ;");
}

TEST(Preprocessor, MissingFinalNewlineLosesAndRepeatsNothing) {
    Pre p = run("float4 f() { return 0; }");
    EXPECT_FALSE(p.diagnostics.hasErrors()) << formatGcc(p.diagnostics);
    EXPECT_EQ(p.words(), "float4 f ( ) { return 0 ; }");
    MemoryFileSystem fs;
    fs.set("fx/n.fxh", "int n; }");
    Pre inc = run("#include \"n.fxh\"\nint m;\n", &fs);
    EXPECT_FALSE(inc.diagnostics.hasErrors()) << formatGcc(inc.diagnostics);
    EXPECT_EQ(inc.words(), "int n ; } int m ;");
}

TEST(Preprocessor, PragmasStayOneToken) {
    Pre p = run("#pragma pack_matrix(row_major)\nfloat4x4 M;\n");
    ASSERT_GE(p.source.tokens.size(), 1u);
    EXPECT_EQ(p.source.tokens[0].kind, TokenKind::Pragma);
    EXPECT_EQ(p.source.tokens[0].text, "#pragma pack_matrix(row_major)");
}

// A `#pragma` with nothing after it is a no-op; Boost.Wave used to do undefined pointer
// arithmetic on it (a fuzzer finding, tests/fixtures/fuzz/empty_pragma.fx runs it under
// the sanitizers). Every spelling comes through as a pragma token, in an included file too
// (`%:` and `??=` are hashes to Wave, and so is one after a comment that ends on its line),
// and the tokens around it keep their lines and columns.
TEST(Preprocessor, EmptyPragmasAreNoOpsInEverySpelling) {
    MemoryFileSystem fs;
    fs.set("fx/p.fxh", "#pragma\nint inc;\n");
    Pre p = run("#pragma\n  #  pragma\n#/**/pragma\r\n#pra\\\ngma\n/*\n*/ #pragma\n#include \"p.fxh\"\nfloat x;\n"
                "%:pragma\n??=pragma\nfloat y; /*\n*/ #pragma\n#pragma", &fs);
    EXPECT_FALSE(p.diagnostics.hasErrors()) << formatGcc(p.diagnostics);
    std::vector<std::string> pragmas;
    for (const auto& t : p.source.tokens)
        if (t.kind == TokenKind::Pragma) pragmas.push_back(t.text);
    EXPECT_EQ(pragmas.size(), 10u) << p.words();
    EXPECT_EQ(p.words().find("inc ;") != std::string::npos, true) << p.words();
    const Token* x = nullptr;
    for (const auto& t : p.source.tokens)
        if (t.text == "x") x = &t;
    ASSERT_NE(x, nullptr);
    EXPECT_EQ(x->line, 9u);
    EXPECT_EQ(x->column, 7u);
}

TEST(Preprocessor, TokenLimitStopsRunawayExpansion) {
    LoadOptions options;
    options.limits.maxMacroExpansionTokens = 50;
    Pre p = run("#define A x x x x x x x x x x\n#define B A A A A A A A A A A\nB\n", nullptr, options);
    ASSERT_TRUE(p.diagnostics.hasErrors());
    EXPECT_EQ(formatGcc(p.diagnostics.items()[0]), "fx/main.fx:3:1: error: preprocessed effect has more than 50 tokens (limit)");
}

TEST(Preprocessor, BackslashIncludePaths) {
    MemoryFileSystem fs;
    fs.set("fx/sub/w.fxh", "int w;\n");
    Pre p = run("#include \"sub\\\\w.fxh\"\n", &fs);
    EXPECT_FALSE(p.diagnostics.hasErrors()) << formatGcc(p.diagnostics);
    EXPECT_EQ(p.words(), "int w ;");
    Pre single = run("#include \"sub\\w.fxh\"\n", &fs);  // as Windows effects write it
    EXPECT_FALSE(single.diagnostics.hasErrors()) << formatGcc(single.diagnostics);
    EXPECT_EQ(single.words(), "int w ;");
}

TEST(Preprocessor, FileSizeLimit) {
    LoadOptions options;
    options.limits.maxFileBytes = 8;
    Pre p = run("float4 tooLong;\n", nullptr, options);
    ASSERT_TRUE(p.diagnostics.hasErrors());
    EXPECT_NE(p.diagnostics.items()[0].message.find("limit of 8"), std::string::npos);
}

}  // namespace
}  // namespace fxrt
