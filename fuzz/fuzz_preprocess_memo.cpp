// libFuzzer target, differential: incremental preprocessing (parse/preprocess_memo.h)
// against a full Boost.Wave run. The input is an effect and an edit of it: the text before
// a line "@@@@" is the saved file, the text after it the next save (no such line: the next
// save is the file with its middle line written twice). The memo preprocesses the first,
// then the second; a fresh full run preprocesses the second. Their tokens (text, kind,
// file, line, column, generated) and diagnostics must be the same, or the target aborts.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fxrt/core/file_system.h"
#include "fxrt/parse/load_options.h"
#include "fxrt/parse/preprocess_memo.h"
#include "fxrt/parse/preprocessor.h"
#include "fx_fuzz_inputs.h"

namespace {

[[noreturn]] void mismatch(const std::string& what) {
    std::fprintf(stderr, "incremental preprocessing differs from a full run: %s\n", what.c_str());
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string_view input(reinterpret_cast<const char*>(data), size);
    std::string saved, next;
    size_t split = input.find("\n@@@@\n");
    if (split != std::string_view::npos) {
        saved = std::string(input.substr(0, split + 1));
        next = std::string(input.substr(split + 6));
    } else {
        saved = std::string(input);
        // The line holding the middle byte, written twice.
        size_t start = saved.rfind('\n', saved.size() / 2);
        start = start == std::string::npos || start + 1 > saved.size() / 2 ? 0 : start + 1;
        size_t end = saved.find('\n', start);
        end = end == std::string::npos ? saved.size() : end + 1;
        next = saved.substr(0, end) + saved.substr(start, end - start) + saved.substr(end);
    }

    static fxrt::MemoryFileSystem fs = [] {
        fxrt::MemoryFileSystem m;
        fxrt::fuzz::addFxIncludes(m);
        return m;
    }();
    static const fxrt::LoadOptions options = fxrt::fuzz::fxLoadOptions(fs);

    fxrt::PreprocessMemo memo;
    fxrt::LoadOptions withMemo = options;
    withMemo.preprocessMemo = &memo;
    fxrt::Diagnostics first, spliced, full;
    fxrt::preprocess(saved, "fuzz/input.fx", withMemo, first);
    fxrt::PreprocessedSource got = fxrt::preprocess(next, "fuzz/input.fx", withMemo, spliced);
    fxrt::PreprocessedSource want = fxrt::preprocess(next, "fuzz/input.fx", options, full);

    if (fxrt::formatGcc(spliced) != fxrt::formatGcc(full)) mismatch("diagnostics");
    if (got.files != want.files) mismatch("file lists");
    if (got.tokens.size() != want.tokens.size()) mismatch("token counts");
    for (size_t i = 0; i < got.tokens.size(); ++i) {
        const fxrt::Token &a = got.tokens[i], &b = want.tokens[i];
        if (a != b) {
            std::string context;
            for (size_t j = i >= 4 ? i - 4 : 0; j < std::min(got.tokens.size(), i + 4); ++j)
                context += "\n  memo '" + got.tokens[j].text + "' " + std::to_string(got.tokens[j].line) + ":" +
                           std::to_string(got.tokens[j].column) + " | full '" + want.tokens[j].text + "' " +
                           std::to_string(want.tokens[j].line) + ":" + std::to_string(want.tokens[j].column);
            mismatch("token " + std::to_string(i) + " '" + a.text + "' vs '" + b.text + "' at " + std::to_string(b.line) +
                     ":" + std::to_string(b.column) + context);
        }
    }
    return 0;
}
