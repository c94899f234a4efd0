// libFuzzer target: the explorer's --batch job list (explorer::parseBatchJobs, JSON through the
// untrusted-JSON parser). BatchJobs.cpp needs nlohmann::json and medialoop_base only, no GL, so
// it is compiled into this target from app/explorer as it is. Every job that parses must have
// a name that is a file name, and the PNG names of the whole batch must differ.
#include "BatchJobs.h"
#include "FuzzSupport.h"

#include <set>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    explorer::BatchFile file;
    bool parsed = false;
    fuzz::expectOnlyInputErrors("parseBatchJobs", [&] {
        file = explorer::parseBatchJobs(text, "/fuzz");
        parsed = true;
    });
    if (!parsed) return 0;
    std::set<std::string> pngs;
    for (const explorer::BatchJob& job : file.jobs) {
        if (!job.error.empty()) continue;
        if (job.name.empty() || job.name.find('/') != std::string::npos) {
            std::fprintf(stderr, "fuzz finding: job name '%s' is no file name\n", job.name.c_str());
            std::abort();
        }
        for (int f = 0; f < std::max(job.turntable, 1); ++f)
            if (!pngs.insert(explorer::batchPngName(job, job.turntable > 0 ? f : -1)).second) {
                std::fprintf(stderr, "fuzz finding: two jobs write %s\n", explorer::batchPngName(job, f).c_str());
                std::abort();
            }
    }
    return 0;
}
