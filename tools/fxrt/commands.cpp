#include "commands.h"

#include <cstdio>

namespace fxrt::cli {

std::vector<OptionSpec> loadOptionSpecs() {
    return {
        {"include-dir", 'I', true, "DIR", "also search DIR for #include files (repeatable)"},
        {"define", 'D', true, "NAME[=VALUE]", "predefine a preprocessor macro (repeatable)"},
        {"root", 0, true, "DIR",
         "the sandbox root: #include, code and texture paths must stay inside DIR (default: the current "
         "directory when the effect lies inside it, else the effect's folder)"},
        {"allow-outside-paths", 0, false, "",
         "let #include and texture paths leave the sandbox root and the -I folders"},
    };
}

LoadOptions loadOptionsFrom(const ParsedArgs& args) {
    LoadOptions options;
    options.includeDirs = args.all("include-dir");
    options.defines = args.all("define");
    options.allowPathsOutside = args.has("allow-outside-paths");
    if (auto root = args.value("root")) options.root = *root;
    return options;
}

int usageError(const std::string& command, const std::string& message) {
    std::fprintf(stderr, "fxrt %s: error: %s\n(see 'fxrt %s --help')\n", command.c_str(), message.c_str(),
                 command.c_str());
    return kExitUsage;
}

static std::vector<OptionSpec> with(std::vector<OptionSpec> a, const std::vector<OptionSpec>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

const std::vector<Command>& allCommands() {
    static const std::vector<Command> commands = {
        {"check", "parse and compile effects, report every problem",
         "fxrt check FILE... [options]",
         "Loads each effect (.fx or .json), cross-compiles every technique (or those given\n"
         "with --technique) and prints\n"
         "diagnostics to stderr as 'path:line:col: error|warning: message'. Prints one\n"
         "OK/FAIL line per file to stdout. Exit 0 when no file has errors, 1 otherwise.\n",
         with({{"strict", 0, false, "", "treat warnings (e.g. a technique that cannot run on GL) as errors"},
               {"technique", 't', true, "T", "compile only technique T (repeatable; the others are still checked "
                                             "for bad entry points and profiles)"},
               {"diagnostics-format", 0, true, "gcc|json|github", kDiagnosticsFormatHelp}},
              loadOptionSpecs()),
         runCheck},
        {"reflect", "print what an effect declares and what its passes use",
         "fxrt reflect FILE [--json] [options]",
         "Prints parameters (type, semantic, annotations, default, which passes use them),\n"
         "textures and render targets, samplers with all states, techniques and passes\n"
         "(shaders, render states, targets, vertex inputs by semantic, sampler units,\n"
         "runnable or why not) and the parameter block layouts. --json prints the same as\n"
         "one JSON document (null = not set in the file; the runtime uses the D3D9 default).\n",
         with({{"json", 0, false, "", "print JSON instead of text"}}, loadOptionSpecs()), runReflect},
        {"compile", "write the generated GLSL and SPIR-V of every pass",
         "fxrt compile FILE --out DIR [options]",
         "Writes DIR/<technique>.<pass>.<stage>.glsl and .spv for every shader of every\n"
         "runnable pass, and DIR/reflection.json. Nothing is written when the effect has errors.\n",
         with({{"out", 'o', true, "DIR", "output folder (created if missing)"},
               {"technique", 't', true, "T", "write only technique T (repeatable)"},
               {"diagnostics-format", 0, true, "gcc|json|github", kDiagnosticsFormatHelp}},
              loadOptionSpecs()),
         runCompile},
        {"convert", "write an effect in fxrt's JSON form",
         "fxrt convert FILE -o OUT.json [--force] [options]",
         "Loads FILE (.fx or .json) and writes the equivalent JSON effect (schema:\n"
         "effects/fxrt-effect.schema.json). An existing OUT is never overwritten unless\n"
         "--force is given; the file is written to a temporary name and renamed into place.\n",
         with({{"output", 'o', true, "OUT.json", "the JSON file to write"},
               {"force", 0, false, "", "overwrite OUT if it exists"}},
              loadOptionSpecs()),
         runConvert},
#ifdef FXRT_CLI_HAS_RUNTIME
        {"render", "render an effect headless on a built-in scene to a PNG",
         "fxrt render EFFECT -o out.png [--technique T] [--scene sphere|cube|plane|fullscreen] [--size WxH]\n"
         "                  [--set Param=value ...] [--texture Name=path ...] [--context osmesa|egl] [options]",
         "Draws the technique (default: the SAS STANDARDSGLOBAL one, else the first runnable one that\n"
         "writes colour, draws on screen and has the mesh's vertex data; a note names those passed\n"
         "over) as an FX Composer host does: its Script's targets, clears, Pass= and loops, each\n"
         "pass drawing the scene's mesh (or --mesh), a full-screen quad (Draw=Buffer) or the scene image (ScriptExternal:\n"
         "--input, else the test card), with a camera looking at the origin; reads the image back and\n"
         "writes it as PNG. Prints the GL renderer and the frame time (median of --timed-frames after the first,\n"
         "which includes llvmpipe's shader JIT). --set values are numbers in HLSL order:\n"
         "--set Tint=1,0,0,1  --set SpecularPower=16.\n",
         with({{"output", 'o', true, "out.png", "the PNG to write"},
               {"technique", 't', true, "T", "technique to draw (default: the SAS one, else the first runnable that previews best)"},
               {"scene", 0, true, "NAME", "sphere (default), cube, plane or fullscreen"},
               {"size", 0, true, "WxH", "image size (default 256x256)"},
               {"set", 0, true, "NAME=VALUE", "set a parameter (repeatable)"},
               {"texture", 0, true, "NAME=PATH", "bind an image file to a texture or sampler (repeatable)"},
               {"allow-missing-textures", 0, false, "",
                "a texture whose file cannot be used draws the error texture without failing (exit 0)"},
               {"context", 0, true, "osmesa|egl", "headless GL context (default osmesa)"},
               {"no-preview-values", 0, false, "",
                "parameters nothing sets stay zero (default: identity matrices, 1 for colours and factors, with a note)"},
               {"mesh", 0, true, "FILE", "draw a mesh file (.obj, .gltf, .glb) instead of the --scene"},
               {"camera", 0, true, "ITEMS", "eye=X,Y,Z target=X,Y,Z up=X,Y,Z fov=DEGREES (any of them; repeatable)"},
               {"time", 0, true, "SECONDS", "TIME of the (first) frame (default 0)"},
               {"frames", 0, true, "N", "write an image sequence of N frames (-o a folder or frame_%04d.png)"},
               {"fps", 0, true, "F", "frames per second of the sequence: TIME advances 1/F a frame (default 30)"},
               {"input", 0, true, "IMAGE", "the scene colour a post-process effect reads (ScriptExternal); default: the test card"},
               {"timed-frames", 0, true, "N", "frames timed after the first (default 10; 0 with --frames)"},
               {"json", 0, true, "FILE", "write the frame's facts as JSON (docs/schema/render-report.schema.json)"}},
              loadOptionSpecs()),
         runRender},
        {"test", "render golden-image test cases and compare them with tolerances",
         "fxrt test MANIFEST [--update-goldens] [--filter PATTERN] [--case NAME]... [--shard K/N] [--out DIR]\n"
         "                  [--junit FILE] [--json FILE] [--diagnostics-format gcc|json|github] [--context osmesa|egl]\n"
         "                  [-I DIR] [-D NAME[=V]] [--root DIR]",
         "Renders every case of the JSON manifest (paths relative to it; reference in the README),\n"
         "compares it with its golden PNG (max channel difference, share of pixels over it,\n"
         "minimum PSNR), prints one PASS/FAIL line per case in manifest order with the case's\n"
         "diagnostics under it, then 'N passed, N failed' ('N updated, N failed' with\n"
         "--update-goldens). A FAIL line names the diff image.\n"
         "DIR gets <case>.actual.png for every case, <case>.diff.png for each mismatch, the goldens\n"
         "copied to DIR/golden/<case>.png and DIR/report.html (summary, failures first; every image\n"
         "inside DIR, so the folder can be archived). Before a run, the files the previous run wrote\n"
         "there (listed in DIR/.fxrt-test-output) are removed; nothing else in DIR is touched.\n"
         "Exit 1 when any case fails: a mismatch, a missing golden, or any error diagnostic while\n"
         "rendering it, such as a texture file that cannot be used (a case's\n"
         "\"allowMissingTextures\": true accepts that one). --update-goldens rewrites the goldens\n"
         "instead, never from a render with errors, and only inside the manifest's folder.\n"
         "--shard K/N runs the cases whose index in the manifest (from 0) modulo N is K-1, so N\n"
         "jobs with K = 1..N run every case exactly once. --case picks cases by exact name\n"
         "(repeatable; an unknown name is an error). -I, -D and --root apply to every case.\n"
         "--junit and --json write reports for CI (also when the manifest has errors).\n",
         with({{"update-goldens", 0, false, "", "write each rendered image as its golden"},
               {"filter", 0, true, "PATTERN", "only cases whose name matches (glob, or substring)"},
               {"case", 0, true, "NAME", "only the case named NAME (repeatable; unknown names are an error)"},
               {"shard", 0, true, "K/N", "only shard K of N (cases by manifest index modulo N), for CI matrices"},
               {"out", 'o', true, "DIR", "where actual/diff images, golden copies and report.html go (default fxrt-test-output)"},
               {"junit", 0, true, "FILE", "write a JUnit XML report (one testcase per case run)"},
               {"json", 0, true, "FILE", "write a JSON report (docs/schema/test-report.schema.json)"},
               {"diagnostics-format", 0, true, "gcc|json|github", kDiagnosticsFormatHelp},
               {"context", 0, true, "osmesa|egl", "headless GL context (default osmesa)"}},
              loadOptionSpecs()),
         runTest},
        {"bench", "measure the dual paraboloid showcase (runs fxrt-showcase)",
         "fxrt bench --out DIR [--size WxH] [--frames K] [--paraboloid N] [--cube M] [--egl]",
         "Renders the dual paraboloid sample headless with the article's method, fxrt's improved\n"
         "one, a cube map and a sphere map, writes their PNGs to DIR and prints generation and\n"
         "frame times (median of K frames after a warm-up). Runs the fxrt-showcase program\n"
         "installed beside fxrt.\n",
         {{"out", 'o', true, "DIR", "where the PNGs go"},
          {"size", 0, true, "WxH", "final image size"},
          {"frames", 0, true, "K", "timed frames per method"},
          {"paraboloid", 0, true, "N", "paraboloid map size"},
          {"cube", 0, true, "M", "cube map face size"},
          {"egl", 0, false, "", "EGL surfaceless instead of OSMesa"}},
         runBench},
#endif
    };
    return commands;
}

}  // namespace fxrt::cli
