// fxrt parse: incremental preprocessing for hot reload.
//
// Boost.Wave takes ~5 ms for the 29 KB showcase effect, half of a reload's own budget, yet
// most saves change a few lines of shader code. A PreprocessMemo keeps the last clean
// preprocessing of one effect (its files as read, the tokens, the macro names and macro
// calls it met). When the next preprocess() of that effect (LoadOptions::preprocessMemo)
// finds every file the same except one edited run of lines that Wave would lex the same
// way in any context — no directive, no macro name, no `_Pragma`/`__LINE__`, not inside a
// macro call, a block comment or a skipped #if branch, in a file included once — it lexes
// just those lines and splices the tokens in, moving the later ones of that file by the
// lines added or removed. Anything else, or any doubt, is a full Wave run. The property
// test (tests/parse/preprocess_memo_test.cpp) checks the spliced tokens equal a full run's
// for random edits of the shipped effects.
//
// Every include is re-read (and every include path probed again) through
// LoadOptions::fileSystem, in the order the full run did, so a RecordingFileSystem sees
// the same dependencies. One memo serves one reloader thread; it is not thread-safe.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace fxrt {

class PreprocessMemo {
public:
    PreprocessMemo();
    ~PreprocessMemo();
    PreprocessMemo(const PreprocessMemo&) = delete;
    PreprocessMemo& operator=(const PreprocessMemo&) = delete;

    struct Stats {
        uint64_t fullRuns = 0;         // Wave ran over everything
        uint64_t incrementalRuns = 0;  // an edit was spliced in (or nothing had changed)
        std::string lastFullRunReason; // why the last preprocess() was not incremental
    };
    const Stats& stats() const;

    struct Entry;  // preprocessor.cpp

private:
    friend struct PreprocessMemoAccess;
    std::unique_ptr<Entry> entry_;
    Stats stats_;
};

}  // namespace fxrt
