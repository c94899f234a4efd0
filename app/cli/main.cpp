// medialoop: medial axis, lfs and eps-sampling of Loop limit surfaces from the command line.
#include "CliCommon.h"
#include "PipelineOptions.h"
#include "medialoop/base/Errors.h"

#include <tbb/global_control.h>

#include <iostream>
#include <new>
#include <sstream>

namespace {
// One line of readable length whatever the input put in it: a 50 MB path or a 300-digit
// number is shown by its ends.
std::string oneLine(const std::string& message) {
    std::istringstream words(message);
    std::string out, word;
    while (words >> word) {
        if (word.size() > 160)
            word = word.substr(0, 100) + "...(" + std::to_string(word.size()) + " characters)..." + word.substr(word.size() - 40);
        out += (out.empty() ? "" : " ") + word;
    }
    return out;
}
}  // namespace

int main(int argc, char** argv) {
    using namespace medialoop;
    cli::GlobalOptions g;
    CLI::App app{"medialoop: medial axis, local feature size and eps-sampling of Loop subdivision limit surfaces"};
    app.require_subcommand(1);
    app.fallthrough();
    app.add_flag("--json", g.json, "Print a machine-readable JSON summary on stdout");
    app.add_flag("-q,--quiet", g.quiet, "No progress bar, no warnings");
    app.add_flag("--progress", g.progress,
                 "Progress lines (stage and percent, every 10 %) on stderr even when it is not a terminal");
    app.add_option("-j,--threads", g.threads, "Worker threads (0: all cores)")->check(medialoop::cli::nonNegativeNumber());

    cli::Commands cmds;
    cli::registerValidate(app, g, cmds);
    cli::registerGenerate(app, g, cmds);
    cli::registerMeshOps(app, g, cmds);
    cli::registerTessellate(app, g, cmds);
    cli::registerAxis(app, g, cmds);
    cli::registerMedialMesh(app, g, cmds);
    cli::registerSample(app, g, cmds);
    cli::registerAnalyze(app, g, cmds);
    cli::registerBench(app, g, cmds);
    cli::registerStudy(app, g, cmds);
    cli::registerRates(app, g, cmds);
    cli::registerRemesh(app, g, cmds);
    cli::registerEvaluate(app, g, cmds);

    cli::installInterruptHandlers();
    try {
        app.parse(argc, argv);
        cli::setProgressLines(g.progress);
        std::unique_ptr<tbb::global_control> threadLimit;
        if (g.threads > 0)
            threadLimit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                                std::size_t(g.threads));
        for (auto& [sub, run] : cmds.entries)
            if (sub->parsed()) {
                const CLI::App* parent = sub->get_parent();
                cli::setCommandName(parent && parent != &app ? parent->get_name() + " " + sub->get_name() : sub->get_name());
                run();
            }
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "medialoop: error: " << oneLine(e.what()) << "\n";
        return 2;
    } catch (const Cancelled&) {
        std::cerr << "medialoop: interrupted: stopped before writing results\n";
        return 130;
    } catch (const cli::Interrupted&) {
        std::cerr << "medialoop: interrupted: stopped before writing results\n";
        return 130;
    } catch (const InputError& e) {
        std::cerr << "medialoop: error: " << oneLine(e.what()) << "\n";
        return 2;
    } catch (const std::bad_alloc&) {
        // A size knob the guards did not bound (or --force): a refusal, not an internal error.
        std::cerr << "medialoop: error: out of memory: the sizes asked for need more memory than this machine has; "
                     "lower them (the level, eps or sample counts)\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "medialoop: internal error: " << oneLine(e.what()) << "\n";
        return 1;
    }
    return 0;
}
