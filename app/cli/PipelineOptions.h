#pragma once
// Options shared by the commands that run the pipeline, named as in the seed.
#include "CliCommon.h"
#include "medialoop/base/OutputFolder.h"
#include "medialoop/pipeline/Pipeline.h"

namespace medialoop::cli {

struct PipelineArgs {
    PipelineParams params;
    std::string outDir;
    bool noCache = false;
    std::string search = "shrinking";
    std::string evaluator = "bfr";
    std::string method = "smooth";  // --method (Pipeline.h's MedialMethod)
    std::string criterion = "tight";  // --criterion (EpsSampling.h's EpsCriterion)
    bool force = false;  // --force: run even above the size limit (SizeGuard.h)
};

void addPipelineOptions(CLI::App* sub, PipelineArgs& a, bool withEps);
// --criterion seed|tight, for the commands that run the eps-sampling.
void addCriterionOption(CLI::App* sub, PipelineArgs& a);

// "; a medial axis (--method M) that meets the surface does that; use --force to run anyway":
// the end of the line for a stage stopped at its budget where lfs comes near 0.
std::string lfsNearZeroHint(const PipelineArgs& a);

// Runs the pipeline with a progress bar, reusing the stages of PREVIOUS (then the mesh's
// warnings, already printed, are not repeated); throws InputError with the stage's message.
std::shared_ptr<const PipelineResult> runWithProgress(PipelineArgs& a, const GlobalOptions& g,
                                                      std::shared_ptr<const PipelineResult> previous = nullptr);

// Before any computation: InputError unless DIR can be created or written (not a file, an
// existing ancestor is a writable directory), so a bad --out fails at once.
void checkOutDir(const std::string& dir);

// The output files as one set (base/OutputFolder.h): write each to stageOutDir(DIR).path(name),
// then publishOutDir moves them all into DIR. An error or a signal before publishing leaves DIR
// as it was (the staging folder goes with the object).
StagedOutputFolder stageOutDir(const std::string& dir);
void publishOutDir(StagedOutputFolder& out);

// The command being run ("sample", "study compare"), set by main before it runs.
void setCommandName(const std::string& name);
// summary.json with a "command" field naming the command that wrote it. When publishOutDir
// finds another command's summary.json in the folder, it keeps it as summary.<command>.json:
// four commands into one folder leave four summaries, not the last one's alone.
void writeSummary(const std::string& path, nlohmann::json summary);

// Creates the output folder (error if it is a file) for commands that write their files in
// place, one by one; prefer stageOutDir.
void prepareOutDir(const std::string& dir);

nlohmann::json paramsJson(const PipelineParams& p);
nlohmann::json timingsJson(const PipelineResult& r);
// The stated lfs error (PipelineParams::lfsErrorTarget): eta, how it was estimated, what was
// refined; null when not estimated.
nlohmann::json lfsErrorJson(const PipelineResult& r);
nlohmann::json sphereStatsJson(const PipelineResult& r);
double peakMemoryMiB();

}  // namespace medialoop::cli
