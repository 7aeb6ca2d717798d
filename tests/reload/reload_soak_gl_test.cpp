// Soak with real GL (label gl): a run of edits — valid, invalid HLSL, truncated, binary
// garbage, deleted, renamed away, include removed — against a running Reloader with the
// real parser and compiler; every new generation becomes a gl::Effect through
// gl::Effect::create from the reloader's snapshot, replacing the one before (the browser's
// swap, without its window). The reloader must report every failure, keep serving the
// last good effect, and GL objects and resident memory must come back to their baseline.
// The plain build makes 1000 edits and checks resident memory grew < 16 MiB after warm-up;
// under AddressSanitizer it makes 200 edits (several times slower) without the memory check
// (ASan's quarantine keeps freed memory resident; LeakSanitizer checks leaks at exit), and
// says so in its output. GL object counts are checked after every edit in both. The soak
// never draws (see swapIfNew). FXRT_GL_SOAK_EDITS overrides the number of edits.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "fxrt/context/graphics_context.h"
#include "fxrt/gl/device.h"
#include "fxrt/gl/effect.h"
#include "fxrt/reload/effect_builder.h"
#include "../gl_presence.h"
#include "save_patterns.h"

namespace fxrt {
namespace {

using namespace std::chrono_literals;
using test::TempDir;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

uint64_t residentBytes() {
    std::ifstream statm("/proc/self/statm");
    uint64_t size = 0, resident = 0;
    statm >> size >> resident;
    return resident * uint64_t(sysconf(_SC_PAGESIZE));
}

double colourOf(const EffectDesc& desc) {
    uint32_t i = desc.findParameter("Colour");
    if (i == kNoIndex || !desc.parameters[i].defaultValue) return -1;
    return desc.parameters[i].defaultValue->numbers.at(0);
}

TEST(ReloadSoakGl, ThousandEditsSwapGlEffectsWithoutLeaks) {
    int edits = kAddressSanitizer ? 200 : 1000;
    if (const char* env = std::getenv("FXRT_GL_SOAK_EDITS")) edits = std::max(1, std::atoi(env));
    if (kAddressSanitizer)
        std::printf("gl soak: AddressSanitizer build: %d edits instead of 1000 and no resident-memory check "
                    "(ASan's quarantine keeps freed memory; LeakSanitizer checks leaks at exit); the plain "
                    "build runs the 1000 edits with the < 16 MiB check\n", edits);
    else if (edits != 1000)
        std::printf("gl soak: FXRT_GL_SOAK_EDITS=%d: not the specified 1000-edit run\n", edits);
    auto context = createHeadlessContext(ContextKind::OSMesa, 16, 16);
    if (!context.context) {
        bool glAbsent = false;
        const std::string why = test::noContextMessage(formatGcc(context.diagnostics), glAbsent);
        if (glAbsent) GTEST_SKIP() << why;
        FAIL() << why;
    }
    auto created = gl::Device::create([&](const char* n) { return context.context->getProcAddress(n); });
    ASSERT_TRUE(created.device) << formatGcc(created.diagnostics);
    gl::Device& device = *created.device;
    const uint64_t objectsWithoutEffect = device.liveObjects();

    TempDir dir;
    const std::string fx = dir.file("soak.fx"), inc = dir.file("inc.fxh"), away = dir.file("soak.fx.renamed");
    ASSERT_TRUE(test::writeFile(inc, "float IncludedValue = 1;\n"));
    ASSERT_TRUE(test::writeFile(fx, test::soakEffectText(0, false, false)));
    ReloadOptions options;
    options.timing.settle = 1ms;
    options.timing.debounce = 8ms;
    Reloader reloader(fx, makeEffectBuilder(), options);
    reloader.start();
    ASSERT_TRUE(reloader.waitForAttempts(1, 30s));

    // The render side: swaps in a new gl::Effect whenever the generation moved.
    std::unique_ptr<gl::Effect> live;
    uint64_t liveGeneration = 0;
    auto swapIfNew = [&](const ReloadSnapshot& s) {
        if (s.generation == liveGeneration || !s.effect) return;
        gl::EffectResult r = gl::Effect::create(device, *s.effect);
        ASSERT_TRUE(r.effect) << formatGcc(r.diagnostics);
        EXPECT_FALSE(r.diagnostics.hasErrors()) << formatGcc(r.diagnostics);
        live = std::move(r.effect);  // the old effect's GL objects go here
        liveGeneration = s.generation;
        // No draw: with one draw per new effect (llvmpipe JIT-compiles at the first draw)
        // resident memory grew ~110 KiB a swap with GL object counts constant (measured
        // 2026-12-14: +27 MiB over 259 swaps), without it +3 MiB; that is left to a Mesa
        // investigation rather than allowed for here.
    };
    swapIfNew(reloader.snapshot());
    ASSERT_TRUE(live);
    const uint64_t objectsWithOneEffect = device.liveObjects();
    ASSERT_GT(objectsWithOneEffect, objectsWithoutEffect);

    std::mt19937 rng(1234);
    double lastGood = 0;
    uint64_t failures = 0, swaps = 0, rssWarm = 0;
    for (int i = 1; i <= edits; ++i) {
        // Warm-up: llvmpipe's JIT and the allocators reach their working size first.
        if (i == std::min(edits, 50)) rssWarm = residentBytes();
        // Every write is a whole file renamed into place: an in-place save caught between its
        // truncate and its write is an empty effect, which loads (0 techniques) and would be
        // served; that race is the watcher's settle time to win, not this soak's subject.
        const int kind = int(rng() % 8);
        const uint64_t before = reloader.attempts();
        bool expectOk = false;
        switch (kind) {
            case 0:  // valid, with or without the include
            case 7:
                ASSERT_TRUE(test::writeFile(inc, "float IncludedValue = 1;\n"));
                ASSERT_TRUE(test::save(test::SavePattern::TempThenRename, fx, test::soakEffectText(i, false, rng() % 2), 1ms));
                expectOk = true;
                break;
            case 1:  // invalid HLSL
                ASSERT_TRUE(test::save(test::SavePattern::TempThenRename, fx, test::soakEffectText(i, true, false), 1ms));
                break;
            case 2: {  // truncated inside the pixel shader's body (a half-written save)
                std::string t = test::soakEffectText(i, false, false);
                const size_t open = t.find("{\n    return"), close = t.find("}\n", open);
                ASSERT_TRUE(test::save(test::SavePattern::TempThenRename, fx, t.substr(0, open + 1 + rng() % (close - open - 1)), 1ms));
                break;
            }
            case 3: {  // binary garbage
                std::string bytes(64 + rng() % 256, '\0');
                for (char& c : bytes) c = char(rng() & 0xff);
                ASSERT_TRUE(test::save(test::SavePattern::TempThenRename, fx, bytes, 1ms));
                break;
            }
            case 4:  // deleted
                if (!std::filesystem::exists(fx)) ASSERT_TRUE(test::writeFile(fx, "garbage that fails {"));
                std::filesystem::remove(fx);
                break;
            case 5:  // renamed away (the effect's path no longer exists)
                if (!std::filesystem::exists(fx)) ASSERT_TRUE(test::writeFile(fx, test::soakEffectText(i, true, false)));
                std::filesystem::rename(fx, away);
                break;
            case 6:  // the include removed
                std::filesystem::remove(inc);
                ASSERT_TRUE(test::save(test::SavePattern::TempThenRename, fx, test::soakEffectText(i, false, true), 1ms));
                break;
        }
        // Wait for a rebuild, then for quiet (no further attempt within 30 ms).
        ASSERT_TRUE(reloader.waitForAttempts(before + 1, 30s)) << "edit " << i << " kind " << kind << " was never rebuilt";
        for (uint64_t seen = reloader.attempts();;) {
            std::this_thread::sleep_for(30ms);
            if (reloader.attempts() == seen) break;
            seen = reloader.attempts();
        }
        ReloadSnapshot s = reloader.snapshot();
        ASSERT_EQ(s.last.succeeded, expectOk) << "edit " << i << " kind " << kind << ": " << formatGcc(s.last.diagnostics);
        if (expectOk) {
            lastGood = i;
            const uint64_t generationBefore = liveGeneration;
            swapIfNew(s);
            if (liveGeneration != generationBefore) ++swaps;
        } else {
            ++failures;
            ASSERT_TRUE(s.last.diagnostics.hasErrors()) << "edit " << i << " kind " << kind << " failed silently";
        }
        ASSERT_TRUE(s.effect) << "edit " << i << ": no effect served";
        ASSERT_EQ(colourOf(s.effect->desc), lastGood) << "edit " << i << ": not serving the last good effect";
        ASSERT_EQ(colourOf(live->desc()), lastGood) << "edit " << i << ": the GL effect is not the last good one";
        // One effect of the same shape is alive at any time: so are the same GL objects.
        ASSERT_EQ(device.liveObjects(), objectsWithOneEffect) << "edit " << i << " kind " << kind << ": GL objects leaked";
    }
    reloader.stop();
    const ReloadSnapshot end = reloader.snapshot();
    EXPECT_GE(end.failures, failures) << "a failed build was not counted";
    EXPECT_GT(swaps, 0u);
    live.reset();
    EXPECT_EQ(device.liveObjects(), objectsWithoutEffect) << "GL objects left after the last effect was destroyed";
    if (!kAddressSanitizer) {
        // (ASan keeps freed memory in quarantine, and LeakSanitizer checks leaks there.)
        // Measured +3 MiB over 1000 edits; keeping 20 KB a build or 60 KB a swap is more.
        const uint64_t growth = residentBytes() > rssWarm ? residentBytes() - rssWarm : 0;
        EXPECT_LT(growth, uint64_t(16) << 20) << "resident memory grew by " << (growth >> 20) << " MiB over the soak";
        std::printf("gl soak: resident-memory check: grew %llu KiB after warm-up (limit 16 MiB)\n",
                    (unsigned long long)(growth >> 10));
    }
    std::printf("gl soak: %d edits, %llu failures reported, %llu GL swaps, RSS %+lld KiB after warm-up\n", edits,
                (unsigned long long)failures, (unsigned long long)swaps,
                (long long)(int64_t(residentBytes()) - int64_t(rssWarm)) / 1024);
}

}  // namespace
}  // namespace fxrt
