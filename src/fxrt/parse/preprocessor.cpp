#include "fxrt/parse/preprocessor.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <boost/wave.hpp>
#include <boost/wave/cpplexer/cpp_lex_iterator.hpp>
#include <boost/wave/cpplexer/cpp_lex_token.hpp>
#include <fmt/format.h>

#include "fxrt/core/path_sandbox.h"
#include "fxrt/parse/preprocess_memo.h"

namespace fxrt {

// What a clean full run saw, for the next run to check against (parse/preprocess_memo.h).
struct PreprocessMemo::Entry {
    std::string path, optionsKey;
    struct FileOp {
        bool read = false;  // readFile(path) (its text is in `texts`), else exists(path) == found
        std::string path;
        bool found = false;
    };
    std::vector<FileOp> fileOps;            // in the order the run made them
    std::vector<std::string> texts;         // per source.files index: the text as read
    std::vector<uint32_t> includeCount;     // per source.files index: #includes that resolved to it
    std::unordered_set<std::string> macroNames;
    struct Call {
        uint32_t file, firstLine, lastLine;  // a function-like macro call, `(` ... `)` included
    };
    std::vector<Call> calls;
    PreprocessedSource source;
    std::map<std::string, std::string> rawIncludes;  // while recording: path -> text as read
};

PreprocessMemo::PreprocessMemo() = default;
PreprocessMemo::~PreprocessMemo() = default;
const PreprocessMemo::Stats& PreprocessMemo::stats() const { return stats_; }

struct PreprocessMemoAccess {
    static std::unique_ptr<PreprocessMemo::Entry>& entry(PreprocessMemo& m) { return m.entry_; }
    static PreprocessMemo::Stats& stats(PreprocessMemo& m) { return m.stats_; }
};

namespace {

namespace wave = boost::wave;

// Wave (Boost 1.74) does arithmetic on a null iterator when a `#pragma` has nothing after
// it on its line: undefined behaviour, found by the fuzzer. An empty pragma does nothing,
// so one space after the name gives Wave a non-empty argument without moving any token the
// user wrote. Wave takes `#`, `%:` and `??=` for the hash, and sees a directive even after a
// block comment that ends on the line, so every hash followed by `pragma` and the end of
// the line is padded, wherever it is (a space at the end of a line changes nothing else).
std::string padEmptyPragmas(std::string text);

// What every source file goes through before Wave reads it: a UTF-8 byte order mark (Windows
// editors write one) is dropped, empty pragmas are padded, and a last line without its
// newline gets one (Wave refuses a directive or a `//` comment that ends the file).
bool isValidUtf8(std::string_view s) {
    for (size_t i = 0; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        const size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
        if (n == 0 || i + n > s.size()) return false;
        for (size_t k = 1; k < n; ++k)
            if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
        i += n;
    }
    return true;
}

// MikuMikuEffect files are Shift-JIS, whose double-byte characters may end in 0x5C, the
// backslash: in a `//` comment that ends a line it would splice the next line into the
// comment, in a string it escapes the next byte. fxc on a Japanese system reads them as
// characters; here the trail byte becomes 0x40 (another character of the same width), so
// no byte moves. Only in text that is not UTF-8, where 0x5C never follows a lead byte.
void neutraliseShiftJisBackslashes(std::string& text) {
    if (isValidUtf8(text)) return;
    for (size_t i = 0; i + 1 < text.size(); ++i) {
        const auto lead = static_cast<unsigned char>(text[i]);
        if (!((lead >= 0x81 && lead <= 0x9F) || (lead >= 0xE0 && lead <= 0xFC))) continue;
        const auto trail = static_cast<unsigned char>(text[i + 1]);
        if (trail < 0x40 || trail == 0x7F || trail > 0xFC) continue;
        if (trail == 0x5C) text[i + 1] = 0x40;
        ++i;  // the pair is one character
    }
}

std::string prepareSourceText(std::string text) {
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
    neutraliseShiftJisBackslashes(text);
    text = padEmptyPragmas(std::move(text));
    if (!text.empty() && text.back() != '\n') text += '\n';
    return text;
}

std::string padEmptyPragmas(std::string text) {
    const size_t n = text.size();
    auto skipSplices = [&](size_t p) {
        for (;;) {
            if (p + 1 < n && text[p] == '\\' && text[p + 1] == '\n') p += 2;
            else if (p + 2 < n && text[p] == '\\' && text[p + 1] == '\r' && text[p + 2] == '\n') p += 3;
            else return p;
        }
    };
    auto skipBlanks = [&](size_t p) {
        for (;;) {
            p = skipSplices(p);
            if (p < n && (text[p] == ' ' || text[p] == '\t' || text[p] == '\f' || text[p] == '\v')) {
                ++p;
            } else if (p + 1 < n && text[p] == '/' && text[p + 1] == '*') {
                size_t close = text.find("*/", p + 2);
                p = close == std::string::npos ? n : close + 2;
            } else {
                return p;
            }
        }
    };
    // The end of a hash at p (`#`, `%:`, `??=`, splices allowed inside), or npos.
    auto hashEnd = [&](size_t p) -> size_t {
        if (text[p] == '#') return p + 1;
        if (text[p] == '%') {
            size_t q = skipSplices(p + 1);
            return q < n && text[q] == ':' ? q + 1 : std::string::npos;
        }
        if (text[p] == '?' && p + 2 < n && text[p + 1] == '?' && text[p + 2] == '=') return p + 3;
        return std::string::npos;
    };
    // Positions right after a hash + `pragma` that ends its line.
    std::vector<size_t> pads;
    for (size_t at = text.find_first_of("#%?"); at != std::string::npos; at = text.find_first_of("#%?", at + 1)) {
        size_t p = hashEnd(at);
        if (p == std::string::npos) continue;
        p = skipBlanks(p);
        std::string_view name = "pragma";
        size_t matched = 0;
        while (matched < name.size() && p < n && text[p] == name[matched]) {
            p = ++matched < name.size() ? skipSplices(p + 1) : p + 1;
        }
        size_t after = skipSplices(p);
        if (matched == name.size() && (after == n || text[after] == '\n' || text[after] == '\r')) pads.push_back(p);
    }
    if (pads.empty()) return text;
    std::sort(pads.begin(), pads.end());
    pads.erase(std::unique(pads.begin(), pads.end()), pads.end());
    std::string padded;
    padded.reserve(n + pads.size());
    size_t copied = 0;
    for (size_t at : pads) {
        padded.append(text, copied, at - copied).push_back(' ');
        copied = at;
    }
    return padded.append(text, copied, std::string::npos);
}

struct Position {
    uint32_t line = 0, column = 0;
    bool operator<=(const Position& o) const { return line < o.line || (line == o.line && column <= o.column); }
};

// What the Wave hooks and the input policy share with the token loop. Wave copies its hook
// object, so the hooks only hold a pointer to this.
struct WaveState {
    const LoadOptions* options = nullptr;
    FileSystem* fileSystem = nullptr;
    PathSandbox* sandbox = nullptr;
    PreprocessedSource* source = nullptr;
    std::map<std::string, std::string> contents;           // resolved path -> text, read once
    std::unordered_map<std::string, uint32_t> waveNames;   // Wave's file name -> files index
    struct Open {
        uint32_t file;
        Position cursor;  // last token read straight from this file
    };
    std::vector<Open> stack;       // the include stack, [0] the effect
    uint32_t lastLocated = 0;      // file found by the last locate_include_file
    std::string includeFailure;    // why the last include failed (message for the diagnostic)
    uint64_t includesOpened = 0;   // files read for #include, counted against maxIncludeOpenings
    struct CaseMismatch {
        uint32_t includingFile, fromLine;  // where to look for the #include line
        std::string written, real;
    };
    std::vector<CaseMismatch> caseWarnings;  // includes found only by ignoring letter case
    bool haveCallSite = false;     // the outermost macro call being expanded
    Token callSite;
    uint64_t expansionWork = 0;    // tokens macro expansions produced, counted at every level
    uint32_t expansionDepth = 0;   // macros being expanded, the outermost one included
    Token outermostCall;           // where the outermost one was used, for the limit diagnostic
    std::string outermostName;
    PreprocessMemo::Entry* record = nullptr;  // what a PreprocessMemo keeps of this run, if any

    uint32_t fileIndex(const std::string& path) {
        auto& files = source->files;
        for (size_t i = 0; i < files.size(); ++i)
            if (files[i] == path) return uint32_t(i);
        files.push_back(path);
        return uint32_t(files.size() - 1);
    }
};

struct InputPolicy {
    template <typename IterContextT>
    class inner {
    public:
        template <typename PositionT>
        static void init_iterators(IterContextT& iterCtx, PositionT const& actPos, wave::language_support language) {
            using iterator_type = typename IterContextT::iterator_type;
            WaveState& state = *iterCtx.ctx.get_hooks().state;
            auto it = state.contents.find(iterCtx.filename.c_str());
            if (it == state.contents.end()) {
                BOOST_WAVE_THROW_CTX(iterCtx.ctx, wave::preprocess_exception, bad_include_file,
                                     iterCtx.filename.c_str(), actPos);
                return;
            }
            iterCtx.instring.assign(it->second.begin(), it->second.end());
            iterCtx.first = iterator_type(iterCtx.instring.begin(), iterCtx.instring.end(),
                                          PositionT(iterCtx.filename), language);
            iterCtx.last = iterator_type();
        }

    private:
        std::string instring;
    };
};

// Thrown from the expansion hooks to abandon a runaway expansion: Wave expands a macro
// completely before the token loop sees its first token, so the loop's count comes too late.
struct ExpansionLimitExceeded {};

struct Hooks : wave::context_policies::default_preprocessing_hooks {
    WaveState* state = nullptr;

    template <typename ContextT>
    bool locate_include_file(ContextT&, std::string& filePath, bool, char const*, std::string& dirPath,
                             std::string& nativeName) {
        WaveState& s = *state;
        const LoadOptions& options = *s.options;
        if (s.stack.size() > options.limits.maxIncludeDepth) {
            // A cycle without include guards recurses until here; name it when it is one:
            // the first file on the stack that comes back, up to its return.
            std::string chain;
            for (size_t i = 0; i < s.stack.size() && chain.empty(); ++i) {
                for (size_t j = i + 1; j < s.stack.size(); ++j) {
                    if (s.stack[j].file != s.stack[i].file) continue;
                    for (size_t k = i; k <= j; ++k)
                        chain += (k == i ? "" : " -> ") + s.source->files[s.stack[k].file];
                    break;
                }
            }
            if (!chain.empty())
                s.includeFailure = fmt::format("include cycle: {} (add an include guard or #pragma once)", chain);
            else
                s.includeFailure = fmt::format("includes nested too deeply (limit {})", options.limits.maxIncludeDepth);
            return false;
        }
        const std::string asWritten = filePath;
        // Effects written on Windows spell folders with backslashes.
        std::replace(filePath.begin(), filePath.end(), '\\', '/');
        if (PathSandbox::isAbsolute(filePath) && !options.allowPathsOutside) {
            s.includeFailure = fmt::format(
                "include path \"{}\" is absolute; effects may only include files inside the sandbox root and "
                "the include folders (allowPathsOutside is off)", filePath);
            return false;
        }
        // fxc's order: the including file's folder, the top-level effect's folder, then -I.
        std::vector<std::string> folders;
        auto addFolder = [&](std::string folder) {
            if (std::find(folders.begin(), folders.end(), folder) == folders.end()) folders.push_back(std::move(folder));
        };
        addFolder(PathSandbox::folderOf(s.source->files[s.stack.back().file]));
        addFolder(PathSandbox::folderOf(s.source->files[0]));
        for (const auto& dir : options.includeDirs) addFolder(dir);
        bool refused = false;
        // The first pass takes exact names; the second, names that differ only in letter case
        // (Windows file systems ignore case, and effects written there rely on it).
        for (int pass = 0; pass < 2; ++pass) {
            for (const auto& folder : folders) {
                std::string candidate = PathSandbox::join(folder, filePath);
                if (pass == 1) {
                    auto real = s.fileSystem->findIgnoringCase(candidate);
                    if (s.record) s.record->fileOps.push_back({false, candidate, false});
                    if (!real) continue;
                    if (!s.sandbox->allows(*real)) {
                        refused = true;
                        continue;
                    }
                    s.caseWarnings.push_back({s.stack.back().file, s.stack.back().cursor.line, asWritten, *real});
                    candidate = *real;
                }
                switch (open(candidate, filePath)) {
                    case Found::Yes:
                        dirPath = candidate;
                        nativeName = candidate;
                        return true;
                    case Found::Refused: refused = true; break;
                    case Found::TooLarge: return false;
                    case Found::No: break;
                }
            }
        }
        if (refused)
            s.includeFailure = fmt::format(
                "include file \"{}\" is outside the sandbox root and the include folders (allowPathsOutside is "
                "off; --root DIR moves the root)", filePath);
        else
            s.includeFailure = fmt::format("cannot open include file \"{}\"", filePath);
        return false;
    }

    enum class Found { Yes, No, Refused, TooLarge };
    // Reads `candidate` once (later includes of it reuse the text) when the sandbox allows it.
    Found open(const std::string& candidate, const std::string& asWritten) {
        WaveState& s = *state;
        const LoadOptions& options = *s.options;
        if (!s.contents.count(candidate)) {
            bool found = s.fileSystem->exists(candidate);
            if (s.record) s.record->fileOps.push_back({false, candidate, found});
            if (!found) return Found::No;
            if (!s.sandbox->allows(candidate)) return Found::Refused;
            if (auto size = s.fileSystem->fileSize(candidate); size && *size > options.limits.maxFileBytes) {
                s.includeFailure = fmt::format("include file \"{}\" is {} bytes, more than the limit of {}", asWritten,
                                               *size, options.limits.maxFileBytes);
                return Found::TooLarge;
            }
            auto text = s.fileSystem->readFile(candidate);
            if (s.record) s.record->fileOps.push_back({true, candidate, bool(text)});
            if (!text) return Found::No;
            if (s.record) s.record->rawIncludes[candidate] = *text;
            if (text->size() > options.limits.maxFileBytes) {
                s.includeFailure = fmt::format("include file \"{}\" is {} bytes, more than the limit of {}", asWritten,
                                               text->size(), options.limits.maxFileBytes);
                return Found::TooLarge;
            }
            s.contents.emplace(candidate, prepareSourceText(std::move(*text)));
        } else if (!s.sandbox->allows(candidate)) {
            return Found::Refused;
        }
        // Every #include processed counts, cached text or not: a few small files that include
        // each other 16 times a level are a fan-out bomb without any new file.
        if (++s.includesOpened > options.limits.maxIncludeOpenings) {
            s.includeFailure = fmt::format("more than {} #include directives processed (limit maxIncludeOpenings)",
                                           options.limits.maxIncludeOpenings);
            return Found::TooLarge;
        }
        s.lastLocated = s.fileIndex(candidate);
        s.waveNames[candidate] = s.lastLocated;
        if (s.record) {
            if (s.record->includeCount.size() <= s.lastLocated) s.record->includeCount.resize(s.lastLocated + 1);
            ++s.record->includeCount[s.lastLocated];
        }
        return Found::Yes;
    }

    template <typename ContextT>
    void opened_include_file(ContextT const&, std::string const& relname, std::string const& absname, bool) {
        state->waveNames[absname] = state->lastLocated;
        state->waveNames[relname] = state->lastLocated;
        state->stack.push_back({state->lastLocated, {}});
    }

    template <typename ContextT>
    void returning_from_include_file(ContextT const&) {
        if (state->stack.size() > 1) state->stack.pop_back();
    }

    template <typename ContextT, typename TokenT, typename ContainerT>
    bool expanding_object_like_macro(ContextT const&, TokenT const&, ContainerT const&, TokenT const& call) {
        enterExpansion(call);
        return false;
    }

    template <typename ContextT, typename TokenT, typename ContainerT, typename IteratorT>
    bool expanding_function_like_macro(ContextT const&, TokenT const&, std::vector<TokenT> const&,
                                       ContainerT const&, TokenT const& call, std::vector<ContainerT> const&,
                                       IteratorT const& seqStart, IteratorT const& seqEnd) {
        if (state->record) recordCall(call, seqStart, seqEnd);
        enterExpansion(call);
        return false;
    }

    template <typename ContextT, typename TokenT, typename ParametersT, typename DefinitionT>
    void defined_macro(ContextT const&, TokenT const& name, bool, ParametersT const&, DefinitionT const&, bool) {
        if (state->record) state->record->macroNames.insert(name.get_value().c_str());
    }

    // The lines a call spans, `(` to `)`: an edit there changes the call's arguments.
    template <typename TokenT, typename IteratorT>
    void recordCall(TokenT const& call, IteratorT const& seqStart, IteratorT const& seqEnd) {
        const auto& pos = call.get_position();
        std::string waveFile(pos.get_file().c_str(), pos.get_file().size());
        auto named = state->waveNames.find(waveFile);
        uint32_t file = named != state->waveNames.end() ? named->second : state->stack.back().file;
        uint32_t first = uint32_t(pos.get_line()), last = first;
        for (IteratorT i = seqStart; i != seqEnd; ++i) last = std::max(last, uint32_t((*i).get_position().get_line()));
        state->record->calls.push_back({file, first, last});
    }

    // Wave's cost is the tokens it copies: each replacement list, and each rescanned result
    // again on its way up. A nested chain (`#define A1 A0 A0` ...) grows exponentially in
    // both, so counting them stops it after a bounded amount of work.
    template <typename ContextT, typename ContainerT>
    void expanded_macro(ContextT const&, ContainerT const& replacement) {
        spend(replacement.size());
    }

    template <typename ContextT, typename ContainerT>
    void rescanned_macro(ContextT const&, ContainerT const& result) {
        if (state->expansionDepth > 0) --state->expansionDepth;
        spend(result.size());
    }

    template <typename TokenT>
    void enterExpansion(TokenT const& call) {
        noteCall(call);
        if (state->expansionDepth++ == 0) {
            state->outermostCall = state->callSite;
            state->outermostName = call.get_value().c_str();
        }
        spend(1);
    }

    void spend(uint64_t tokens) {
        state->expansionWork += tokens;
        if (state->expansionWork > state->options->limits.maxMacroExpansionWork) throw ExpansionLimitExceeded{};
    }

    // Only a call written in the current file, after what was read, is the outermost one;
    // calls inside macro bodies carry their definition's position.
    template <typename TokenT>
    void noteCall(TokenT const& call) {
        auto& open = state->stack.back();
        const auto& pos = call.get_position();
        std::string waveFile(pos.get_file().c_str(), pos.get_file().size());
        auto named = state->waveNames.find(waveFile);
        if (named == state->waveNames.end() && state->stack.size() == 1)  // the effect, by its absolute path
            named = state->waveNames.emplace(waveFile, 0).first;
        if (named == state->waveNames.end() || named->second != open.file) return;
        Position p{uint32_t(pos.get_line()), uint32_t(pos.get_column())};
        if (!(open.cursor <= p)) return;
        state->haveCallSite = true;
        state->callSite.file = open.file;
        state->callSite.line = p.line;
        state->callSite.column = p.column;
        // The call's name was read from the file: what comes back from before it (the macro's
        // body, even one #defined a line above) is expansion, not text of the file.
        open.cursor = p;
    }
};

// C99 rather than C++: HLSL headers shared with C++ test __cplusplus, which C++ mode
// predefines (and Wave will not #undef), and C++'s `and`/`or` tokens do not exist.
const wave::language_support kLanguage = wave::language_support(
    wave::support_c99 | wave::support_option_variadics | wave::support_option_long_long |
    wave::support_option_emit_pragma_directives | wave::support_option_include_guard_detection |
    wave::support_option_no_character_validation);

using WaveToken = wave::cpplexer::lex_token<>;
using LexIterator = wave::cpplexer::lex_iterator<WaveToken>;
using Context = wave::context<std::string::iterator, LexIterator, InputPolicy, Hooks>;

TokenKind kindOf(wave::token_id id) {
    if (IS_CATEGORY(id, wave::IdentifierTokenType) || IS_CATEGORY(id, wave::KeywordTokenType) ||
        IS_CATEGORY(id, wave::BoolLiteralTokenType))
        return TokenKind::Identifier;
    if (IS_CATEGORY(id, wave::IntegerLiteralTokenType) || IS_CATEGORY(id, wave::FloatingLiteralTokenType) ||
        wave::token_id(BASE_TOKEN(id)) == wave::T_PP_NUMBER)
        return TokenKind::Number;
    if (IS_CATEGORY(id, wave::StringLiteralTokenType)) return TokenKind::String;
    if (IS_CATEGORY(id, wave::CharacterLiteralTokenType)) return TokenKind::Char;
    return TokenKind::Punct;
}

bool isSpace(wave::token_id id) {
    return IS_CATEGORY(id, wave::WhiteSpaceTokenType) || IS_CATEGORY(id, wave::EOLTokenType) ||
           IS_CATEGORY(id, wave::EOFTokenType) || BASE_TOKEN(id) == wave::T_PLACEHOLDER ||
           BASE_TOKEN(id) == wave::T_PLACEMARKER;
}

// Wave's text is "<severity>: <what>: <argument>"; the diagnostic has its own severity.
std::string waveMessage(std::string text, int code) {
    for (std::string_view prefix : {"fatal error: ", "error: ", "warning: ", "remark: "}) {
        if (text.rfind(prefix, 0) == 0) {
            text.erase(0, prefix.size());
            break;
        }
    }
    auto argument = [&](std::string_view what) -> std::string {
        size_t at = text.find(what);
        return at == std::string::npos ? std::string() : text.substr(at + what.size());
    };
    if (code == wave::preprocess_exception::error_directive) {
        std::string arg = argument("#pragma wave stop(): ");
        if (!arg.empty() || text.find("#error") != std::string::npos) return "#error " + arg;
    }
    if (code == wave::preprocess_exception::warning_directive) {
        std::string arg = argument("#warning directive: ");
        return "#warning " + arg;
    }
    return text;
}

// The `#include` line naming `written` at or after line `fromLine` of `text` (the hooks learn
// of an include without its position).
SourceLocation includeLineOf(std::string_view text, const std::string& file, uint32_t fromLine,
                             const std::string& written) {
    size_t pos = 0;
    uint32_t line = 1;
    for (; pos < text.size(); ++line) {
        size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        std::string_view l = text.substr(pos, end - pos);
        size_t hash = l.find_first_not_of(" \t");
        if (line >= fromLine && hash != std::string_view::npos && l[hash] == '#' &&
            l.find("include") != std::string_view::npos && l.find(written) != std::string_view::npos)
            return {file, line, uint32_t(hash + 1)};
        pos = end + 1;
    }
    return {file, std::max(fromLine, 1u), 1};
}

// Wave places directive errors at column 0; the user wants the '#'.
uint32_t directiveColumn(const SourceLocation& where, const WaveState& state, std::string_view mainText) {
    std::string_view text = mainText;
    if (where.file != state.source->files[0]) {
        auto it = state.contents.find(where.file);
        if (it == state.contents.end()) return where.column;
        text = it->second;
    }
    size_t pos = 0;
    for (uint32_t line = 1; line < where.line && pos != std::string_view::npos; ++line) {
        pos = text.find('\n', pos);
        if (pos != std::string_view::npos) ++pos;
    }
    if (pos == std::string_view::npos) return where.column;
    size_t first = text.find_first_not_of(" \t", pos);
    if (first == std::string_view::npos || text[first] != '#') return where.column;
    return uint32_t(first - pos + 1);
}

}  // namespace

namespace {

// One preprocessing of an effect through Wave: the state the hooks share, the token loop and
// the diagnostics it reports. The hooks and `state` point into it, so it is never copied.
class WaveRun {
public:
    WaveRun(std::string_view text, const std::string& path, const LoadOptions& options, Diagnostics& diagnostics,
            PreprocessMemo::Entry* record)
        : m_text(text), m_path(path), m_options(options), m_diagnostics(diagnostics), m_record(record),
          m_sandbox(path, options.root, options.includeDirs, options.allowPathsOutside) {
        m_source.files.push_back(path);
        m_state.options = &options;
        m_state.fileSystem = options.fileSystem ? options.fileSystem : &m_disk;
        m_state.sandbox = &m_sandbox;
        m_state.source = &m_source;
        m_state.stack.push_back({0, {}});
        m_state.waveNames[path] = 0;
        m_state.record = record;
        m_hooks.state = &m_state;
    }
    WaveRun(const WaveRun&) = delete;
    WaveRun& operator=(const WaveRun&) = delete;

    PreprocessedSource run();

private:
    using Iterator = Context::iterator_type;

    void configure(Context& ctx) const;
    void readTokens(Context& ctx);
    bool readToken(Iterator& it, const Iterator& end, bool& consumed);
    Token tokenAt(const WaveToken& t, wave::token_id id);
    uint32_t fileIndexOfWaveName(std::string_view waveFile);
    void place(Token& token, const Position& p, uint32_t fileIndex);
    bool mergeHalfSuffix(const Token& token);
    bool reportWaveError(wave::preprocess_exception const& e);
    void reportExpansionLimit();
    void warnCaseMismatches(std::string_view input);
    void recordMacroNames(Context& ctx);
    void collectObjectMacros(Context& ctx);
    SourceLocation locationOf(const std::string& waveFile, size_t line, size_t column) const;

    std::string_view m_text;
    const std::string& m_path;
    const LoadOptions& m_options;
    Diagnostics& m_diagnostics;
    PreprocessMemo::Entry* m_record;
    PreprocessedSource m_source;
    DiskFileSystem m_disk;
    PathSandbox m_sandbox;
    WaveState m_state;
    Hooks m_hooks;
    uint64_t m_tokenCount = 0;
    // Most tokens name the same file as the one before: the last lookup is kept to skip the
    // map (and the std::string a lookup would build) then.
    std::string m_lastWaveFile;
    uint32_t m_lastFileIndex = UINT32_MAX;
};

PreprocessedSource WaveRun::run() {
    if (m_text.size() > m_options.limits.maxFileBytes) {
        m_diagnostics.error({m_path, 0, 0}, fmt::format("file is {} bytes, more than the limit of {}", m_text.size(),
                                                        m_options.limits.maxFileBytes));
        return std::move(m_source);
    }
    std::string input = prepareSourceText(std::string(m_text));
    if (input.empty()) input += '\n';
    try {
        Context ctx(input.begin(), input.end(), m_path.c_str(), m_hooks);
        configure(ctx);
        readTokens(ctx);
        warnCaseMismatches(input);
        recordMacroNames(ctx);
        collectObjectMacros(ctx);
    } catch (wave::cpp_exception const& e) {
        m_diagnostics.error(locationOf(e.file_name(), e.line_no(), e.column_no()), waveMessage(e.description(), -1));
    } catch (std::exception const& e) {
        m_diagnostics.error({m_path, 0, 0}, fmt::format("preprocessor failed: {}", e.what()));
    }
    return std::move(m_source);
}

void WaveRun::configure(Context& ctx) const {
    ctx.set_language(kLanguage);
    ctx.set_max_include_nesting_depth(m_options.limits.maxIncludeDepth + 4);
    for (const auto& define : m_options.defines) ctx.add_macro_definition(define);
}

// Every token until the end, a limit, or an error Wave cannot go on after.
void WaveRun::readTokens(Context& ctx) {
    auto it = ctx.begin();
    auto end = ctx.end();
    // After a recoverable error thrown by ++it, *it is still the token already taken:
    // advance again rather than taking it twice.
    bool consumed = false;
    m_source.tokens.reserve(m_text.size() / 5);
    for (;;) {
        try {
            if (!readToken(it, end, consumed)) break;
        } catch (wave::preprocess_exception const& e) {
            if (!reportWaveError(e)) break;
        } catch (ExpansionLimitExceeded const&) {
            reportExpansionLimit();
            break;
        } catch (wave::cpplexer::lexing_exception const& e) {
            m_diagnostics.error(locationOf(e.file_name(), e.line_no(), e.column_no()), waveMessage(e.description(), -1));
            break;
        }
    }
}

// Takes the next token Wave gives into the source; false once there is none to take.
bool WaveRun::readToken(Iterator& it, const Iterator& end, bool& consumed) {
    m_state.expansionDepth = 0;  // a token comes out only once every expansion is done
    if (consumed) {
        ++it;
        consumed = false;
    }
    if (it == end) return false;
    const WaveToken& t = *it;
    wave::token_id id = wave::token_id(t);
    consumed = true;
    if (isSpace(id)) return true;
    Token token = tokenAt(t, id);
    if (++m_tokenCount > m_options.limits.maxMacroExpansionTokens) {
        m_diagnostics.error(m_source.location(token), fmt::format("preprocessed effect has more than {} tokens (limit)",
                                                                  m_options.limits.maxMacroExpansionTokens));
        return false;
    }
    if (BASE_TOKEN(id) == wave::T_PP_PRAGMA) {
        // Keep the pragma line as one token; the HLSL writer gives it its own line.
        token.kind = TokenKind::Pragma;
        std::string line = "#pragma";
        for (++it; it != end; ++it) {
            wave::token_id inner = wave::token_id(*it);
            if (IS_CATEGORY(inner, wave::EOLTokenType) || IS_CATEGORY(inner, wave::EOFTokenType)) break;
            line += it->get_value().c_str();
        }
        token.text = line;
        m_source.tokens.push_back(std::move(token));
        return it != end;
    }
    if (mergeHalfSuffix(token)) return true;
    m_source.tokens.push_back(std::move(token));
    return true;
}

Token WaveRun::tokenAt(const WaveToken& t, wave::token_id id) {
    const auto& pos = t.get_position();
    Token token;
    token.kind = kindOf(id);
    token.text = t.get_value().c_str();
    std::string_view waveFile(pos.get_file().c_str(), pos.get_file().size());
    place(token, Position{uint32_t(pos.get_line()), uint32_t(pos.get_column())}, fileIndexOfWaveName(waveFile));
    return token;
}

// The files index of the file Wave names `waveFile`; UINT32_MAX when it is none of them.
uint32_t WaveRun::fileIndexOfWaveName(std::string_view waveFile) {
    if (waveFile != m_lastWaveFile) {
        auto named = m_state.waveNames.find(std::string(waveFile));
        if (named == m_state.waveNames.end() && m_state.stack.size() == 1) {
            // Wave names the effect by its absolute path.
            named = m_state.waveNames.emplace(std::string(waveFile), 0).first;
        }
        m_lastWaveFile = waveFile;
        m_lastFileIndex = named == m_state.waveNames.end() ? UINT32_MAX : named->second;
    }
    return m_lastFileIndex;
}

// A token read straight from the open file is where Wave says; any other came out of a macro
// and is placed at the call that expanded it (else where the file was read up to).
void WaveRun::place(Token& token, const Position& p, uint32_t fileIndex) {
    auto& open = m_state.stack.back();
    if (fileIndex == open.file && open.cursor <= p) {
        token.file = open.file;
        token.line = p.line;
        token.column = p.column;
        open.cursor = p;
        return;
    }
    token.generated = true;
    if (m_state.haveCallSite) {
        token.file = m_state.callSite.file;
        token.line = m_state.callSite.line;
        token.column = m_state.callSite.column;
    } else {
        token.file = open.file;
        token.line = open.cursor.line;
        token.column = open.cursor.column;
    }
}

// Wave's C lexer splits HLSL's half literal `1.5h` into `1.5` and `h`: true when `token` was
// that `h` and is now part of the number before it.
bool WaveRun::mergeHalfSuffix(const Token& token) {
    if (token.kind != TokenKind::Identifier || (token.text != "h" && token.text != "H") || m_source.tokens.empty())
        return false;
    Token& prev = m_source.tokens.back();
    if (prev.kind == TokenKind::Number && !prev.generated && !token.generated && prev.file == token.file &&
        prev.line == token.line && prev.column + prev.text.size() == token.column &&
        prev.text.find_first_of("xX") == std::string::npos) {
        prev.text += token.text;
        return true;
    }
    return false;
}

// Reports an error or warning Wave threw; true when preprocessing goes on after it.
bool WaveRun::reportWaveError(wave::preprocess_exception const& e) {
    SourceLocation where = locationOf(e.file_name(), e.line_no(), e.column_no());
    const bool badInclude = e.get_errorcode() == wave::preprocess_exception::bad_include_file;
    std::string message;
    if (badInclude && !m_state.includeFailure.empty()) {
        message = m_state.includeFailure;
        m_state.includeFailure.clear();
    } else {
        message = waveMessage(e.description(), e.get_errorcode());
    }
    if (badInclude) where.column = directiveColumn(where, m_state, m_text);
    if (where.column == 0 && where.line != 0) where.column = 1;
    auto severity = e.get_severity();
    if (severity == wave::util::severity_remark || severity == wave::util::severity_warning) {
        m_diagnostics.warning(where, message);
    } else {
        m_diagnostics.error(where, message);
    }
    return e.is_recoverable() && !badInclude;
}

void WaveRun::reportExpansionLimit() {
    m_diagnostics.error(m_source.location(m_state.outermostCall),
                        fmt::format("expanding macro '{}' copies more than {} tokens, counted at every "
                                    "nesting level (limit maxMacroExpansionWork)",
                                    m_state.outermostName, m_options.limits.maxMacroExpansionWork));
}

void WaveRun::warnCaseMismatches(std::string_view input) {
    for (const auto& mismatch : m_state.caseWarnings) {
        const std::string& including = m_source.files[mismatch.includingFile];
        std::string_view within = input;
        if (mismatch.includingFile != 0) {
            auto it = m_state.contents.find(including);
            within = it == m_state.contents.end() ? std::string_view() : std::string_view(it->second);
        }
        m_diagnostics.warning(includeLineOf(within, including, mismatch.fromLine, mismatch.written),
                              fmt::format("include \"{}\" found as \"{}\" only by ignoring letter case (the file "
                                          "system here tells case apart; rename the file or fix the #include)",
                                          mismatch.written, mismatch.real));
    }
}

// The macros defined at the end, for a PreprocessMemo to tell which edits can touch an expansion.
void WaveRun::recordMacroNames(Context& ctx) {
    if (!m_record) return;
    for (auto name = ctx.macro_names_begin(); name != ctx.macro_names_end(); ++name)
        m_record->macroNames.insert((*name).c_str());
    // An option's macro the effect #undefs is in neither list: name it from the option.
    for (const auto& define : m_options.defines) m_record->macroNames.insert(define.substr(0, define.find_first_of("=(")));
}

// Wave keeps every definition to the end; the loader reads the object-like ones written by the
// effect or its options (not Wave's own __FILE__, __STDC__ ...) for host names they alias.
void WaveRun::collectObjectMacros(Context& ctx) {
    for (auto name = ctx.macro_names_begin(); name != ctx.macro_names_end(); ++name) {
        bool functionLike = false, predefined = false;
        Context::position_type where;
        std::vector<Context::token_type> parameters;
        Context::token_sequence_type definition;
        if (!ctx.get_macro_definition(*name, functionLike, predefined, where, parameters, definition) || functionLike ||
            predefined)
            continue;
        ObjectMacro macro{(*name).c_str(), {}};
        for (const auto& token : definition)
            if (!isSpace(wave::token_id(token))) macro.body.emplace_back(token.get_value().c_str());
        m_source.objectMacros.push_back(std::move(macro));
    }
}

SourceLocation WaveRun::locationOf(const std::string& waveFile, size_t line, size_t column) const {
    auto named = m_state.waveNames.find(waveFile);
    std::string file = named != m_state.waveNames.end() ? m_source.files[named->second] : waveFile;
    if (named == m_state.waveNames.end() && m_state.stack.size() == 1) file = m_path;
    return {file, uint32_t(line), uint32_t(column)};
}

PreprocessedSource preprocessWithWave(std::string_view text, const std::string& path, const LoadOptions& options,
                                      Diagnostics& diagnostics, PreprocessMemo::Entry* record) {
    return WaveRun(text, path, options, diagnostics, record).run();
}

// ---- incremental preprocessing (parse/preprocess_memo.h) ----

std::string optionsKey(const std::string& path, const LoadOptions& options) {
    std::string key = path;
    for (const auto& d : options.defines) key += "\n-D" + d;
    for (const auto& i : options.includeDirs) key += "\n-I" + i;
    key += "\n-root" + options.root;
    const LoadLimits& l = options.limits;
    key += fmt::format("\n{} {} {} {} {}", options.allowPathsOutside, l.maxFileBytes, l.maxIncludeDepth,
                       l.maxMacroExpansionTokens, l.maxMacroExpansionWork);
    key += fmt::format(" {}", l.maxIncludeOpenings);
    return key;
}

// Wave's lexer alone over whole lines of one file: the tokens a full run would give them
// when they are outside any macro call and directive. False when Wave would not lex them
// as plain tokens (an unknown character, an unterminated literal).
bool lexPlainLines(std::string_view lines, uint32_t file, uint32_t firstLine, std::vector<Token>& out) {
    std::string text(lines);
    if (text.empty() || text.back() != '\n') text += '\n';
    try {
        LexIterator it(text.begin(), text.end(), WaveToken::position_type("span", firstLine, 1), kLanguage);
        for (LexIterator end; it != end; ++it) {
            wave::token_id id = wave::token_id(*it);
            if (IS_CATEGORY(id, wave::EOFTokenType)) break;
            if (isSpace(id)) continue;
            if (BASE_TOKEN(id) == wave::T_UNKNOWN || IS_CATEGORY(id, wave::PPTokenType)) return false;
            Token token;
            token.kind = kindOf(id);
            token.text = (*it).get_value().c_str();
            token.file = file;
            token.line = uint32_t((*it).get_position().get_line());
            token.column = uint32_t((*it).get_position().get_column());
            // As the token loop does: `1.5h` is one half literal, not `1.5` and `h`.
            if (token.kind == TokenKind::Identifier && (token.text == "h" || token.text == "H") && !out.empty()) {
                Token& prev = out.back();
                if (prev.kind == TokenKind::Number && prev.line == token.line &&
                    prev.column + prev.text.size() == token.column && prev.text.find_first_of("xX") == std::string::npos) {
                    prev.text += token.text;
                    continue;
                }
            }
            out.push_back(std::move(token));
        }
    } catch (std::exception const&) {
        return false;
    }
    return true;
}

bool inBlockComment(std::string_view text, size_t end) {
    enum { Code, Line, Block, String, Char } state = Code;
    for (size_t i = 0; i < end; ++i) {
        char c = text[i], next = i + 1 < end ? text[i + 1] : '\0';
        switch (state) {
        case Code:
            if (c == '/' && next == '/') state = Line, ++i;
            else if (c == '/' && next == '*') state = Block, ++i;
            else if (c == '"') state = String;
            else if (c == '\'') state = Char;
            break;
        case Line:
            if (c == '\n' && (i == 0 || text[i - 1] != '\\')) state = Code;
            break;
        case Block:
            if (c == '*' && next == '/') state = Code, ++i;
            break;
        case String:
        case Char:
            if (c == '\\') ++i;
            else if (c == (state == String ? '"' : '\'') || c == '\n') state = Code;
            break;
        }
    }
    return state == Block || state == String || state == Char;
}

// Text that could be a directive, a splice, a comment boundary or a trigraph/digraph '#'.
const char* unsafeText(std::string_view lines) {
    if (lines.find('#') != std::string_view::npos) return "a directive";
    if (lines.find('\\') != std::string_view::npos) return "a backslash";
    if (lines.find("/*") != std::string_view::npos || lines.find("*/") != std::string_view::npos) return "a block comment";
    if (lines.find("??") != std::string_view::npos || lines.find("%:") != std::string_view::npos) return "a trigraph or digraph";
    return nullptr;
}

bool isMacroLike(const Token& t, const PreprocessMemo::Entry& e) {
    return t.kind == TokenKind::Identifier &&
           (e.macroNames.count(t.text) || t.text.rfind("__", 0) == 0 || t.text == "_Pragma" || t.text == "defined");
}

size_t countLines(std::string_view text) { return size_t(std::count(text.begin(), text.end(), '\n')); }

// Splices the one edited file's changed lines into e.source; false (with the reason) when
// only a full run can say what they mean.
bool spliceEdit(PreprocessMemo::Entry& e, uint32_t file, const std::string& now, std::string& reason) {
    const std::string& was = e.texts[file];
    // Lines are counted by '\n' here; Wave also ends a line at a lone '\r' and may stop at a NUL.
    for (const std::string* text : {&was, &now}) {
        for (size_t cr = text->find('\r'); cr != std::string::npos; cr = text->find('\r', cr + 1))
            if (cr + 1 == text->size() || (*text)[cr + 1] != '\n') return reason = "the file has a lone carriage return", false;
        if (text->find('\0') != std::string::npos) return reason = "the file has a NUL character", false;
    }
    size_t prefix = 0;
    while (prefix < was.size() && prefix < now.size() && was[prefix] == now[prefix]) ++prefix;
    size_t suffix = 0;
    const size_t maxSuffix = std::min(was.size(), now.size()) - prefix;
    while (suffix < maxSuffix && was[was.size() - 1 - suffix] == now[now.size() - 1 - suffix]) ++suffix;
    // Whole lines: from the start of the first changed line to the end of the last one.
    size_t start = prefix;
    while (start > 0 && was[start - 1] != '\n') --start;
    size_t wasEnd = was.size() - suffix, nowEnd = now.size() - suffix;
    bool aligned = (wasEnd == start || was[wasEnd - 1] == '\n') && (nowEnd == start || now[nowEnd - 1] == '\n');
    if (!aligned) {
        size_t newline = was.find('\n', wasEnd);  // inside the common suffix
        size_t extend = (newline == std::string::npos ? was.size() : newline + 1) - wasEnd;
        wasEnd += extend;
        nowEnd += extend;
    }
    std::string_view wasLines(was.data() + start, wasEnd - start), nowLines(now.data() + start, nowEnd - start);
    for (std::string_view lines : {wasLines, nowLines}) {
        if (const char* what = unsafeText(lines)) return reason = fmt::format("the edit has {}", what), false;
    }
    if (inBlockComment(was, start)) return reason = "the edit is inside a comment or literal", false;

    const uint32_t firstLine = uint32_t(1 + countLines(std::string_view(was).substr(0, start)));
    const uint32_t wasLineCount = uint32_t(countLines(wasLines) + (!wasLines.empty() && wasLines.back() != '\n'));
    const uint32_t afterLine = firstLine + wasLineCount;  // first line after the edit, in the old text
    const int64_t delta = int64_t(countLines(nowLines)) - int64_t(countLines(wasLines));
    if (delta != 0) {
        for (const auto& text : e.texts)
            if (text.find("__LINE__") != std::string::npos) return reason = "lines moved and __LINE__ is used", false;
    }

    std::vector<Token> wasTokens, nowTokens;
    if (!lexPlainLines(wasLines, file, firstLine, wasTokens) || !lexPlainLines(nowLines, file, firstLine, nowTokens))
        return reason = "the edited lines do not lex as plain tokens", false;
    for (const auto* tokens : {&wasTokens, &nowTokens})
        for (const Token& t : *tokens)
            if (isMacroLike(t, e)) return reason = fmt::format("the edit uses the macro name '{}'", t.text), false;
    for (const auto& call : e.calls) {
        if (call.file == file && call.firstLine <= afterLine && call.lastLine + 1 >= firstLine)
            return reason = "the edit touches a macro call's lines", false;
    }

    // Where the old lines' tokens are in the stream: one run, equal to a plain lexing.
    std::vector<Token>& tokens = e.source.tokens;
    size_t begin = tokens.size(), end = 0, found = 0;
    std::optional<size_t> before, after;  // the file's last token before the edit, first after it
    for (size_t i = 0; i < tokens.size(); ++i) {
        const Token& t = tokens[i];
        if (t.file != file) continue;
        if (t.line < firstLine) {
            before = i;
        } else if (t.line >= afterLine) {
            if (!after) after = i;
        } else {
            begin = std::min(begin, i);
            end = i + 1;
            ++found;
        }
    }
    if (found != wasTokens.size() || (found && end - begin != found))
        return reason = "the old lines' tokens are not plain text of the file", false;
    for (size_t i = 0; i < found; ++i) {
        const Token& t = tokens[begin + i];
        const Token& w = wasTokens[i];
        if (t.generated || t.kind != w.kind || t.text != w.text || t.line != w.line || t.column != w.column)
            return reason = "the old lines' tokens are not plain text of the file", false;
    }
    if (!found) {
        // Lines without tokens: the new ones go between the neighbours, which must be next to
        // each other with no directive (an #include, an #if) between them.
        if (before && after && *after != *before + 1) return reason = "the edit is next to an include", false;
        if (!before && !after) return reason = "the file has no tokens", false;
        size_t from = 0, to = was.size();
        auto lineStart = [&](uint32_t line) {
            size_t pos = 0;
            for (uint32_t l = 1; l < line && pos != std::string::npos; ++l) {
                pos = was.find('\n', pos);
                if (pos != std::string::npos) ++pos;
            }
            return pos == std::string::npos ? was.size() : pos;
        };
        if (before) from = lineStart(tokens[*before].line);
        if (after) to = std::min(was.size(), lineStart(tokens[*after].line + 1));
        std::string_view around(was.data() + from, to - from);
        if (around.find('#') != std::string_view::npos || around.find("%:") != std::string_view::npos ||
            around.find("??") != std::string_view::npos)
            return reason = "a directive is next to the edit", false;
        begin = end = before ? *before + 1 : *after;
    }
    if (begin > 0 && (tokens[begin - 1].generated || isMacroLike(tokens[begin - 1], e)))
        return reason = "the edit follows a macro use", false;
    if (end < tokens.size() && tokens[end].generated) return reason = "the edit precedes a macro use", false;

    if (delta != 0) {
        // The file's later lines moved (its macro-produced tokens sit at their calls in it).
        for (size_t i = 0; i < tokens.size(); ++i)
            if ((i < begin || i >= end) && tokens[i].file == file && tokens[i].line >= afterLine)
                tokens[i].line = uint32_t(int64_t(tokens[i].line) + delta);
        for (auto& call : e.calls)
            if (call.file == file && call.firstLine >= afterLine) {
                call.firstLine = uint32_t(int64_t(call.firstLine) + delta);
                call.lastLine = uint32_t(int64_t(call.lastLine) + delta);
            }
    }
    tokens.erase(tokens.begin() + begin, tokens.begin() + end);
    tokens.insert(tokens.begin() + begin, std::make_move_iterator(nowTokens.begin()), std::make_move_iterator(nowTokens.end()));
    e.texts[file] = now;
    return true;
}

// The memo's tokens for this text, when every file read is as before but for one edit that
// can be spliced in; nullopt (with the reason) when a full run is needed.
std::optional<PreprocessedSource> preprocessFromMemo(PreprocessMemo::Entry& e, std::string_view text,
                                                     const std::string& path, const LoadOptions& options,
                                                     std::string& reason) {
    if (e.path != path || e.optionsKey != optionsKey(path, options)) return reason = "another effect or other options", std::nullopt;
    if (text.size() > options.limits.maxFileBytes) return reason = "the file is over the size limit", std::nullopt;
    DiskFileSystem disk;
    FileSystem& fs = options.fileSystem ? *options.fileSystem : disk;
    std::optional<uint32_t> changed;
    std::string changedText;
    auto compare = [&](uint32_t file, std::string_view now) {
        if (now == e.texts[file]) return true;
        if (changed) return false;
        changed = file;
        changedText = now;
        return true;
    };
    if (!compare(0, text)) return reason = "more than one file changed", std::nullopt;
    // Every probe and read again, in order: the dependencies a full run would record.
    for (const auto& op : e.fileOps) {
        if (!op.read) {
            if (fs.exists(op.path) != op.found) return reason = "an include search found other files", std::nullopt;
            continue;
        }
        auto now = fs.readFile(op.path);
        auto index = std::find(e.source.files.begin(), e.source.files.end(), op.path);
        if (!now || now->size() > options.limits.maxFileBytes || index == e.source.files.end())
            return reason = fmt::format("include {} cannot be read as before", op.path), std::nullopt;
        if (!compare(uint32_t(index - e.source.files.begin()), *now)) return reason = "more than one file changed", std::nullopt;
    }
    if (changed) {
        uint32_t file = *changed;
        if (file > 0 && (file >= e.includeCount.size() || e.includeCount[file] != 1))
            return reason = "the edited file is included more than once", std::nullopt;
        if (!spliceEdit(e, file, changedText, reason)) return std::nullopt;
        if (e.source.tokens.size() > options.limits.maxMacroExpansionTokens) return reason = "over the token limit", std::nullopt;
    }
    return e.source;
}

}  // namespace

PreprocessedSource preprocess(std::string_view text, const std::string& path, const LoadOptions& options,
                              Diagnostics& diagnostics) {
    PreprocessMemo* memo = options.preprocessMemo;
    if (!memo) return preprocessWithWave(text, path, options, diagnostics, nullptr);

    auto& entry = PreprocessMemoAccess::entry(*memo);
    auto& stats = PreprocessMemoAccess::stats(*memo);
    std::string reason = "no earlier run";
    if (entry) {
        if (auto source = preprocessFromMemo(*entry, text, path, options, reason)) {
            ++stats.incrementalRuns;
            stats.lastFullRunReason.clear();
            return std::move(*source);
        }
        entry.reset();  // a failed splice may have been half done
    }
    ++stats.fullRuns;
    stats.lastFullRunReason = reason;
    auto record = std::make_unique<PreprocessMemo::Entry>();
    Diagnostics local;
    PreprocessedSource source = preprocessWithWave(text, path, options, local, record.get());
    // Only a clean run is kept: a later splice could not reproduce warnings.
    if (local.items().empty()) {
        record->path = path;
        record->optionsKey = optionsKey(path, options);
        record->texts.resize(source.files.size());
        record->texts[0] = std::string(text);
        for (size_t i = 1; i < source.files.size(); ++i) {
            auto raw = record->rawIncludes.find(source.files[i]);
            if (raw == record->rawIncludes.end()) return source;  // not read by us: do not keep it
            record->texts[i] = raw->second;
        }
        record->rawIncludes.clear();
        record->includeCount.resize(source.files.size());
        record->source = source;
        entry = std::move(record);
    }
    diagnostics.append(local);
    return source;
}

}  // namespace fxrt
