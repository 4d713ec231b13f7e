// The `oitref` command line: its subcommands (render, reference, compare, validate, export,
// composite, report, sweep and sweep merge, list), each declared with its options by one
// add...Command function, and the run of the one given; exit_status.h decides the exit status.
#include "compare_command.h"
#include "composite_command.h"
#include "exit_status.h"
#include "export_command.h"
#include "list_command.h"
#include "printf.h"
#include "progress_bar.h"
#include "render_command.h"
#include "report_command.h"
#include "staged_output.h"
#include "sweep_command.h"
#include "sweep_manifest.h"
#include "validate_command.h"

#include "oit/registry.h"
#include "raster/executor.h"
#include "scenes/input_file.h"
#include "scenes/scene_loader.h"

#include <CLI/CLI.hpp>

#include <charconv>
#include <iostream>
#include <map>
#include <unistd.h>

namespace {

// "x,y" with two non-negative integers, or bad input.
std::pair<int, int> parsePixel(const std::string& text) {
    int x = 0, y = 0;
    const char* const end = text.data() + text.size();
    const auto [p1, e1] = std::from_chars(text.data(), end, x);
    const bool ok = e1 == std::errc() && p1 != end && *p1 == ',';
    const auto [p2, e2] = ok ? std::from_chars(p1 + 1, end, y) : std::from_chars_result{end, e1};
    if (!ok || e2 != std::errc() || p2 != end || x < 0 || y < 0)
        throw oitref::InputError("--debug-pixel expects x,y (two pixel coordinates), got '" + text +
                                 "'");
    return {x, y};
}

// A number option's value must be finite (and, for tolerances, not negative): CLI11's ranges
// compare, and every comparison with NaN is false, so a NaN would pass a range and reach the code.
CLI::Validator finiteNumber(bool nonNegative) {
    return CLI::Validator(
        [nonNegative](const std::string& text) {
            double v = 0;
            const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
            if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v) ||
                (nonNegative && v < 0))
                return std::string("expected a finite number") + (nonNegative ? " >= 0" : "") +
                       ", got '" + text + "'";
            return std::string();
        },
        nonNegative ? "FINITE>=0" : "FINITE");
}

// A percentage: a finite number in [0, 100] (CLI::Range lets a NaN through, as above).
CLI::Validator percentage() {
    return CLI::Validator(
        [](const std::string& text) {
            double v = 0;
            const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
            if (ec != std::errc() || end != text.data() + text.size() || !(v >= 0 && v <= 100))
                return "expected a percentage in [0, 100], got '" + text + "'";
            return std::string();
        },
        "0..100");
}

// How --help shows the values an option takes.
std::string typeName(const oitref::OptionSpec& spec) {
    switch (spec.kind) {
    case oitref::OptionSpec::Kind::Integer: return "INT";
    case oitref::OptionSpec::Kind::Number: return "NUMBER";
    case oitref::OptionSpec::Kind::Choice: break;
    case oitref::OptionSpec::Kind::Flag: return "";
    }
    std::string words;
    for (const std::string_view c : spec.choices)
        words += (words.empty() ? "" : "|") + std::string(c);
    return "{" + words + "}";
}

// The options of the strategies, the execution mode and the light-culling pass, for render and
// validate.
void addStrategyOptions(CLI::App* cmd, oitref::StrategyOptions& s, oitref::ExecutionMode& mode,
                        oitref::LightGridSettings& lightGrid) {
    const std::map<std::string, oitref::ExecutionMode> modes{
        {"tile", oitref::ExecutionMode::TileParallel},
        {"contended", oitref::ExecutionMode::Contended}};
    cmd->add_option("--mode", mode,
                    "tile: each tile on one thread, deterministic (default); contended: the "
                    "threads insert into the same pixels at once (A-buffer strategies only)")
        ->transform(CLI::CheckedTransformer(modes, CLI::ignore_case));
    // Each strategy's own options, as its registry row names them.
    for (const oitref::OptionSpec* spec : oitref::strategyOptionSpecs()) {
        std::string readers;
        for (const std::string_view id : oitref::strategiesReading(*spec))
            readers += (readers.empty() ? "" : ", ") + std::string(id);
        const std::string flag = "--" + std::string(spec->name);
        const std::string help = std::string(spec->help) + " [" + readers + "]";
        if (spec->kind == oitref::OptionSpec::Kind::Flag) {
            cmd->add_flag_callback(
                flag, [&s, spec] { s.set(*spec, "true"); }, help);
            continue;
        }
        cmd->add_option_function<std::string>(
               flag, [&s, spec](const std::string& text) { s.set(*spec, text); }, help)
            ->check(CLI::Validator(
                [spec](const std::string& text) {
                    // CLI11 puts the option's name before the message: once is enough.
                    std::string error = oitref::checkOptionValue(*spec, text);
                    const std::string named = "--" + std::string(spec->name) + ": ";
                    if (error.starts_with(named)) error.erase(0, named.size());
                    return error;
                },
                ""))
            ->type_name(typeName(*spec))
            ->default_str(std::string(spec->defaultValue));
    }
    const std::map<std::string, oitref::LightCulling> cullings{
        {"none", oitref::LightCulling::None},
        {"raster", oitref::LightCulling::Raster},
        {"analytic", oitref::LightCulling::Analytic}};
    cmd->add_option("--light-culling", lightGrid.culling,
                    "Light grid of the A-buffer strategies' shade-compositing pass: none (every "
                    "light), raster (light proxies rasterized conservatively, seed 000) or "
                    "analytic (screen-space bounds of each light's sphere)")
        ->transform(CLI::CheckedTransformer(cullings, CLI::ignore_case));
    cmd->add_option("--light-cell", lightGrid.cellSize, "Light grid cell size in pixels")
        ->capture_default_str()
        ->check(CLI::Range(1, 1024));
    cmd->add_option("--light-slices", lightGrid.depthSlices,
                    "Depth-aware light culling: slices of view depth per light-grid cell "
                    "(clustered shading; 0 = a 2D grid)")
        ->capture_default_str()
        ->check(CLI::Range(0, 64));
}

// How an image made elsewhere is read: its colour space, alpha convention and row order.
void addForeignImageOptions(CLI::App* cmd, oitref::ForeignImageOptions& input, const char* which) {
    cmd->add_option_function<std::string>(
           "--input-colorspace",
           [&input](const std::string& text) {
               input.colorSpace = oitref::parseInputColorSpace(text);
           },
           std::string("Colour space of ") + which +
               " (default from the file: PNG/JPEG sRGB, EXR linear)")
        ->check(CLI::IsMember({"srgb", "linear"}));
    cmd->add_option_function<std::string>(
           "--input-alpha",
           [&input](const std::string& text) { input.alpha = oitref::parseInputAlpha(text); },
           std::string("Alpha convention of ") + which +
               " (default from the file: PNG straight, EXR premultiplied)")
        ->check(CLI::IsMember({"straight", "premultiplied"}));
    cmd->add_flag("--flip-y", input.flipY,
                  std::string("The first row of ") + which +
                      " is the bottom one (a glReadPixels read-back)");
}

// idiff's pass/fail thresholds.
void addThresholdOptions(CLI::App* cmd, oitref::CompareThresholds& t, const char* failNames,
                         const std::string& of) {
    cmd->add_option(failNames, t.fail,
                    "Per-channel error beyond which a pixel " + of + " fails (after quantization)")
        ->capture_default_str()
        ->check(finiteNumber(true));
    cmd->add_option("--failpercent", t.failPercent, "Pass while at most this % of the pixels fail")
        ->capture_default_str()
        ->check(percentage());
    cmd->add_option("--hardfail", t.hardFail, "Fail when any pixel is off by more than this")
        ->check(finiteNumber(true));
}

// `validate`'s command line, filled by parsing: shared by the command and by `sweep`, which
// parses every job's arguments with it before any job runs.
struct ValidateCli {
    oitref::ValidateCommandOptions options;
    std::string debugPixel;
    bool quiet = false;
    CLI::App* cmd = nullptr;
};

void addValidateCommand(CLI::App& app, ValidateCli& v) {
    v.options.threads = oitref::Executor::hardwareThreads();
    v.cmd = app.add_subcommand(
        "validate",
        "Compare strategies, or images made elsewhere (--image), with the ground truth; exit 3 "
        "when a strategy breaks its guarantee or an image fails");
    v.cmd->add_option("--scene", v.options.scene, "Scene file or NAME[:key=value,...]")
        ->capture_default_str();
    v.cmd
        ->add_option("--strategy", v.options.strategy,
                     "Strategy id, ids separated by commas, or 'all'")
        ->capture_default_str();
    v.cmd->add_option("--out", v.options.out,
                      "Write images and error, SSIM, FLIP and depth-complexity heat maps "
                      "here");
    v.cmd->add_option("--json", v.options.json,
                      "Write every figure, verdict, timing and counter, per strategy and "
                      "frame, to this JSON file (docs/results-schema.md)");
    v.cmd->add_option("--csv", v.options.csv,
                      "Write one row per strategy or image and frame to this CSV file");
    v.cmd->add_option("--width", v.options.width, "Override the scene's width in pixels");
    v.cmd->add_option("--height", v.options.height, "Override the scene's height in pixels");
    v.cmd->add_option("--frames", v.options.frames,
                      "Validate the first N frames of the camera path and print each "
                      "strategy's popping (change of its error between frames)");
    v.cmd
        ->add_option("--first-frame", v.options.firstFrame,
                     "Validate the camera path from this frame on (with --frames: that many)")
        ->capture_default_str();
    v.cmd->add_option("--threads", v.options.threads, "Worker threads; 0 = synchronous")
        ->capture_default_str()
        ->check(CLI::Range(0, 1024));
    v.cmd
        ->add_option("--tolerance", v.options.tolerance,
                     "A fixed absolute tolerance for the exact classes instead of the "
                     "bound derived from float rounding")
        ->check(finiteNumber(true));
    addStrategyOptions(v.cmd, v.options.strategyOptions, v.options.mode, v.options.lightGrid);
    v.cmd->add_flag("--exact", v.options.exact,
                    "Hold every selected strategy to the exact class (e.g. blend-unsorted on "
                    "a scene drawn back to front)");
    v.cmd->add_option("--image", v.options.images,
                      "Validate this image made elsewhere (EXR, PNG, ...) as if it were a "
                      "strategy; repeatable. Without --strategy, no strategy is run");
    addForeignImageOptions(v.cmd, v.options.input, "the --image files");
    v.cmd->add_option("--debug-pixel", v.debugPixel,
                      "x,y: for a deep --image, print its samples and the truth's surfaces "
                      "at that pixel");
    addThresholdOptions(v.cmd, v.options.imageThresholds, "--fail", "of an --image");
    v.cmd->add_flag("--quiet", v.quiet, "No progress line");
    v.cmd->add_flag("--strict", v.options.strict,
                    "Exact within K layers (ppll-postsort): judge the pixels deeper than its "
                    "array too");
}

// Parses the arguments of a `validate` run (after "validate") as the command would; throws
// InputError with CLI11's message when they are refused.
void checkValidateArgs(const std::vector<std::string>& args) {
    CLI::App parser;
    ValidateCli v;
    addValidateCommand(parser, v);
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    reversed.push_back("validate");
    try {
        parser.parse(reversed);
    } catch (const CLI::ParseError& e) {
        // --help and --version end a parse as "successes" whose message is CLI11's note to
        // the programmer; for a job they are options it cannot take.
        if (e.get_exit_code() == 0)
            throw oitref::InputError("asks for help (--help or -h): not an option a job can take");
        throw oitref::InputError(e.what());
    }
}

// --allow-path, for every command that reads files named inside other files.
void addAllowPath(CLI::App* cmd, std::vector<std::string>& roots) {
    cmd->add_option("--allow-path", roots,
                    "A folder where files named inside other files (meshes, glTF buffers, "
                    "images, scenes) may lie besides the naming file's own folder; repeatable "
                    "(docs/security.md)");
}

// `render` and `reference`: they take the same options (reference has no --strategy); one set
// of option values, filled by whichever subcommand runs.
struct RenderCli {
    oitref::RenderCommandOptions options;
    std::string debugPixel;
    bool quiet = false;
    CLI::App* render = nullptr;
    CLI::App* reference = nullptr;
};

void addRenderCommands(CLI::App& app, RenderCli& r) {
    oitref::RenderCommandOptions& render = r.options;
    std::string& debugPixel = r.debugPixel;
    bool& quiet = r.quiet;
    render.threads = oitref::Executor::hardwareThreads();
    const auto addCommon = [&](CLI::App* cmd, const char* debugHelp) {
        cmd->add_option("--scene", render.scene,
                        "Scene file, or NAME[:key=value,...] of a built-in or catalogue scene")
            ->capture_default_str();
        cmd->add_option("--out", render.out, "Output folder")->capture_default_str();
        cmd->add_option("--width", render.width, "Override the scene's width in pixels");
        cmd->add_option("--height", render.height, "Override the scene's height in pixels");
        cmd->add_option("--threads", render.threads,
                        "Worker threads; 0 = synchronous single-thread path")
            ->capture_default_str()
            ->check(CLI::Range(0, 1024));
        cmd->add_option("--frames", render.frames,
                        "Render only the first N frames of a camera path");
        cmd->add_option("--debug-pixel", debugPixel, debugHelp);
        cmd->add_flag("--quiet", quiet,
                      "No progress line (there is none when stderr is not a terminal)");
    };
    CLI::App* renderCmd = app.add_subcommand("render", "Render a scene with one strategy or all");
    renderCmd
        ->add_option("--strategy", render.strategy,
                     "Strategy id, ids separated by commas, or 'all'")
        ->capture_default_str();
    addCommon(renderCmd, "x,y: print that pixel's fragments, its exact composite, and each "
                         "strategy's value and error there");
    addStrategyOptions(renderCmd, render.strategyOptions, render.mode, render.lightGrid);
    CLI::App* referenceCmd = app.add_subcommand(
        "reference", "Render the ground truth: every surface along each pixel's ray (Embree), "
                     "composited exactly");
    addCommon(referenceCmd, "x,y: print that pixel's fragments and exact composite, and the "
                            "reference's value there");
    referenceCmd->add_flag("--deep", render.deep,
                           "Also write reference.deep.exr: every pixel's surfaces, nearest first "
                           "(R, G, B, A premultiplied, Z = ZBack = window depth, drawIndex, "
                           "primitiveId, objectId)");
    renderCmd->add_flag("--deep", render.deep,
                        "A-buffer strategies: also write STRATEGY.deep.exr, the surfaces each "
                        "pixel composited, nearest first (channels as reference --deep)");
    r.render = renderCmd;
    r.reference = referenceCmd;
}

void addCompareCommand(CLI::App& app, oitref::CompareCommandOptions& compare) {
    CLI::App* compareCmd = app.add_subcommand(
        "compare", "Error figures between an image and a reference (RGBA, or RGB when one has no "
                   "alpha): max, mean, RMSE, PSNR, pixels over the threshold, the worst pixel; "
                   "exit 3 when it fails");
    compareCmd->add_option("A", compare.a, "The image under test (EXR, PNG, JPEG, TIFF, ...)")
        ->required();
    compareCmd->add_option("B", compare.b, "The reference (usually oitref's EXR)")->required();
    addThresholdOptions(compareCmd, compare.thresholds, "--fail,--tolerance", "of A");
    compareCmd
        ->add_option("--warn", compare.thresholds.warn,
                     "Warn (without failing) when pixels are off by more than this")
        ->check(finiteNumber(true));
    compareCmd
        ->add_option("--warnpercent", compare.thresholds.warnPercent,
                     "Warn only when more than this % of the pixels are over --warn")
        ->capture_default_str()
        ->check(percentage());
    addForeignImageOptions(compareCmd, compare.input, "A");
    compareCmd->add_option("--diff", compare.diff, "Write an error heat map (PNG) here");
}

CLI::App* addExportCommand(CLI::App& app, oitref::ExportCommandOptions& exportOptions) {
    CLI::App* exportCmd = app.add_subcommand(
        "export", "Write one frame of a scene for a GPU program: scene.gltf + scene.bin (glTF 2.0) "
                  "and frame.json (the exact matrices, draw order, materials, lights)");
    exportCmd->add_option("--scene", exportOptions.scene, "Scene file or NAME[:key=value,...]")
        ->capture_default_str();
    exportCmd->add_option("--out", exportOptions.out, "Output folder")->capture_default_str();
    exportCmd->add_option("--width", exportOptions.width, "Override the scene's width in pixels");
    exportCmd->add_option("--height", exportOptions.height,
                          "Override the scene's height in pixels");
    exportCmd->add_option("--frame", exportOptions.frame, "Frame of the scene's camera path")
        ->capture_default_str();
    return exportCmd;
}

void addCompositeCommand(CLI::App& app, oitref::CompositeCommandOptions& composite) {
    CLI::App* compositeCmd = app.add_subcommand(
        "composite", "Composite a deep EXR exactly (front to back, in double) into a flat EXR");
    compositeCmd->add_option("DEEP", composite.in, "The deep image")->required();
    compositeCmd->add_option("--out", composite.out, "The flat EXR to write")->required();
}

CLI::App* addReportCommand(CLI::App& app, oitref::ReportCommandOptions& report) {
    CLI::App* reportCmd = app.add_subcommand(
        "report", "One self-contained HTML page from results files (validate --json): per scene "
                  "the error table, plots of error against time and memory, the images side by "
                  "side with a wipe and a flip, and the heat maps");
    reportCmd->add_option("RESULTS", report.results, "Results JSON files, in page order")
        ->required();
    reportCmd->add_option("--out", report.out, "The HTML file to write")->capture_default_str();
    reportCmd->add_option("--title", report.title, "The page's title")->capture_default_str();
    return reportCmd;
}

// `sweep` and its `sweep merge`: one set of option values for both; --shard is parsed once the
// command is known to run.
struct SweepCli {
    oitref::SweepCommandOptions options;
    std::string shard;
    bool noReport = false;
    CLI::App* cmd = nullptr;
    CLI::App* merge = nullptr;
};

void addSweepCommand(CLI::App& app, SweepCli& s) {
    oitref::SweepCommandOptions& sweep = s.options;
    CLI::App* sweepCmd = app.add_subcommand(
        "sweep", "Run a sweep's jobs (scenes x option sets x frames x strategies, each a validate "
                 "run), all of them and merge, or one shard of them (docs/sweeps.md)");
    sweepCmd->add_option("MANIFEST", sweep.manifest, "The sweep's manifest (JSON)");
    sweepCmd->add_option("--shard", s.shard, "i/n: run the jobs i, i + n, i + 2n, ... (1-based)");
    sweepCmd->add_option("--out", sweep.out, "The sweep's folder")->capture_default_str();
    sweepCmd->add_flag("--no-report", s.noReport,
                       "No report.html (it embeds every image of every job)");
    CLI::App* mergeCmd = sweepCmd->add_subcommand(
        "merge", "Merge the shards' results into one results file per scene and option set, a "
                 "CSV, sweep.json and report.html; exit 2 naming the jobs without results");
    mergeCmd->add_option("MANIFEST", sweep.manifest, "The sweep's manifest (JSON)")->required();
    mergeCmd->add_option("--out", sweep.out, "The sweep's folder")->capture_default_str();
    mergeCmd->add_flag("--no-report", s.noReport,
                       "No report.html (it embeds every image of every job)");
    sweepCmd->require_subcommand(0, 1);
    s.cmd = sweepCmd;
    s.merge = mergeCmd;
}

void addListCommand(CLI::App& app, bool& listJson) {
    CLI::App* listCmd =
        app.add_subcommand("list", "List built-in scenes, catalogue scene files and strategies");
    listCmd->add_flag("--json", listJson,
                      "One JSON document: scenes, strategies (class, options, the option that "
                      "sizes their memory) and options (kind, default, range, readers)");
}

}  // namespace

int main(int argc, char** argv) {
    // First, while this is the only thread: Ctrl-C and kill remove the run's staging folder.
    oitref::installInterruptCleanup();
    CLI::App app{"oitref: a CPU reference implementation of order-independent transparency"};
    app.require_subcommand(1);

    // In the order --help lists them.
    RenderCli renderCli;
    addRenderCommands(app, renderCli);
    oitref::RenderCommandOptions& render = renderCli.options;
    oitref::CompareCommandOptions compare;
    addCompareCommand(app, compare);
    ValidateCli validateCli;
    addValidateCommand(app, validateCli);
    oitref::ValidateCommandOptions& validate = validateCli.options;
    CLI::App* validateCmd = validateCli.cmd;
    oitref::ExportCommandOptions exportOptions;
    CLI::App* exportCmd = addExportCommand(app, exportOptions);
    oitref::CompositeCommandOptions composite;
    addCompositeCommand(app, composite);
    oitref::ReportCommandOptions report;
    CLI::App* reportCmd = addReportCommand(app, report);
    SweepCli sweepCli;
    addSweepCommand(app, sweepCli);
    oitref::SweepCommandOptions& sweep = sweepCli.options;
    bool listJson = false;
    addListCommand(app, listJson);
    // Last, so that it ends each command's options.
    std::vector<std::string> allowedRoots;
    for (CLI::App* cmd : {renderCli.render, renderCli.reference, validateCmd, exportCmd, reportCmd,
                          sweepCli.cmd, sweepCli.merge})
        addAllowPath(cmd, allowedRoots);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help
        std::cerr << "oitref: error: " << e.what() << "\n";
        return 2;
    }

    return oitref::runReportingErrors(
        [&] {
            for (const std::string& root : allowedRoots) oitref::allowInputRoot(root);
            if (app.got_subcommand("list")) {
                listJson ? oitref::printListJson(std::cout) : oitref::printList(std::cout);
                return 0;
            }
            if (app.got_subcommand("compare")) return oitref::runCompare(compare, std::cout);
            if (app.got_subcommand("report")) return oitref::runReport(report, std::cout);
            if (app.got_subcommand("sweep")) {
                if (sweep.manifest.empty()) throw oitref::InputError("sweep: no MANIFEST given");
                // This very binary, even if a rebuild replaces its file during the sweep.
                sweep.self = "/proc/self/exe";
                sweep.report = !sweepCli.noReport;
                if (sweepCli.merge->parsed())
                    return oitref::runSweepMerge(sweep, checkValidateArgs, std::cout);
                if (sweepCli.cmd->count("--shard") > 0)
                    sweep.shard = oitref::parseShard(sweepCli.shard);
                return oitref::runSweep(sweep, checkValidateArgs, std::cout);
            }
            if (app.got_subcommand("composite")) return oitref::runComposite(composite, std::cout);
            if (app.got_subcommand("export"))
                return oitref::runExport(exportOptions, std::cout, std::cerr);
            if (app.got_subcommand("validate")) {
                if (!validate.images.empty() && validateCmd->count("--strategy") == 0)
                    validate.strategy.clear();
                if (validateCmd->count("--debug-pixel") > 0)
                    validate.debugPixel = parsePixel(validateCli.debugPixel);
                validate.command.assign(argv, argv + argc);
                validate.progress = oitref::showProgress(STDERR_FILENO, validateCli.quiet);
                return oitref::runValidate(validate, std::cout, std::cerr);
            }
            render.reference = app.got_subcommand("reference");
            CLI::App* cmd = render.reference ? renderCli.reference : renderCli.render;
            render.progress = oitref::showProgress(STDERR_FILENO, renderCli.quiet);
            if (cmd->count("--debug-pixel") > 0)
                render.debugPixel = parsePixel(renderCli.debugPixel);
            return oitref::runRender(render, std::cout, std::cerr);
        },
        std::cerr);
}
