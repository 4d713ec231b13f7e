// `oitref sweep` and `oitref sweep merge` (sweep_command.h): the jobs run as child processes,
// their results found and checked, and merged per scene and option set; the guard of the sweep's
// folder that both run first is sweep_folder.h's.
#include "sweep_command.h"

#include "atomic_file.h"
#include "exit_status.h"
#include "printf.h"
#include "report_command.h"
#include "results_document.h"
#include "sweep_folder.h"
#include "sweep_manifest.h"
#include "validate_results.h"

#include "scenes/input_file.h"

#include <cerrno>
#include <chrono>
#include <fcntl.h>
#include <map>
#include <ostream>
#include <signal.h>
#include <sstream>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <tuple>
#include <unistd.h>

namespace oitref {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path jobsFolder(const SweepCommandOptions& o) {
    return o.out / "jobs";
}
fs::path resultsOf(const SweepCommandOptions& o, const SweepJob& j) {
    return jobsFolder(o) / (j.id + ".json");
}

// The job's results, when its file is there and is this job's (its command line holds the
// job's arguments); nothing when there is no file.
std::optional<json> jobResults(const SweepCommandOptions& o, const SweepJob& j) {
    const fs::path file = resultsOf(o, j);
    if (!fs::exists(file)) return std::nullopt;
    // validate writes the JSON last, after the images and the CSV; without them it is not done.
    if (!fs::exists(jobsFolder(o) / (j.id + ".csv")) || !fs::is_directory(jobsFolder(o) / j.id))
        return std::nullopt;
    // A sweep's folder may come back from elsewhere: its files, links resolved, lie in it.
    json doc = readResults(containedPath(file, o.out, o.out.string(), "job's results"));
    std::vector<std::string> command;
    try {
        command = doc.at("command").get<std::vector<std::string>>();
        (void)doc.at("pass").get<bool>();
    } catch (const json::exception& e) {
        throw InputError(file.string() + ": not a well-formed results document: " + e.what());
    }
    std::vector<std::string> expected = {"validate"};
    expected.insert(expected.end(), j.validateArgs.begin(), j.validateArgs.end());
    if (command.size() < expected.size() + 1 ||
        !std::equal(expected.begin(), expected.end(), command.begin() + 1))
        throw InputError(file.string() +
                         " holds the results of another job (of another manifest?): "
                         "remove it, or sweep into another --out");
    // Its strategies are the job's, each once and in order, whatever its command line says.
    std::vector<std::string> ids;
    try {
        for (const json& s : doc.at("strategies")) ids.push_back(s.at("id").get<std::string>());
    } catch (const json::exception& e) {
        throw InputError(file.string() + ": not a well-formed results document: " + e.what());
    }
    if (ids != j.strategies)
        throw InputError(file.string() + " lists the strategies " + strategyList(ids) +
                         "; its job " + j.id + " runs " + strategyList(j.strategies));
    return doc;
}

// Runs `oitref validate` for the job, its output in the job's log; returns its exit status
// (-1 when it did not exit). The child dies with this process (PR_SET_PDEATHSIG), so that a
// killed shard leaves no job running on.
int runJob(const SweepCommandOptions& o, const SweepJob& j) {
    // argv[0] names the binary (for the job's recorded command); exec takes /proc/self/exe.
    std::error_code ec;
    const fs::path binary = fs::read_symlink(o.self, ec);
    std::vector<std::string> args = {ec ? o.self.string() : binary.string(), "validate"};
    args.insert(args.end(), j.validateArgs.begin(), j.validateArgs.end());
    const fs::path folder = jobsFolder(o);
    args.insert(args.end(),
                {"--quiet", "--json", resultsOf(o, j).string(), "--csv",
                 (folder / (j.id + ".csv")).string(), "--out", (folder / j.id).string()});
    for (const fs::path& root : allowedInputRoots())
        args.insert(args.end(), {"--allow-path", root.string()});
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string log = (folder / (j.id + ".log")).string();
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("cannot start a job: fork failed");
    if (pid == 0) {
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent) _exit(127);  // the shard died before the line above
        // Not through a link planted since the folder was checked.
        const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0644);
        if (fd >= 0) {
            dup2(fd, STDOUT_FILENO);
            dup2(fd, STDERR_FILENO);
            close(fd);
        }
        execv(o.self.c_str(), argv.data());
        _exit(127);
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Each file name of a job's results, under role keys, made relative to the sweep's folder.
void prefixFiles(json& files, const std::string& prefix) {
    for (auto& [role, name] : files.items()) name = prefix + name.get<std::string>();
}

// One scene and option set: its jobs' documents by frame and group, merged into one results
// document as a validate run of all those frames and strategies would have written it.
json mergeGroup(const SweepManifest& m, const std::vector<const SweepJob*>& jobs,
                const std::map<int, json>& docs) {
    const SweepJob& first = *jobs.front();
    json merged = docs.at(first.index);
    std::vector<std::string> command = {
        "oitref",     "validate",
        "--scene",    m.sceneArgs[std::size_t(first.sceneIndex)],
        "--strategy", strategyList(m.strategies),
        "--frames",   std::to_string(m.sceneFrames[std::size_t(first.sceneIndex)]),
        "--threads",  std::to_string(m.threads)};
    if (m.width > 0) command.insert(command.end(), {"--width", std::to_string(m.width)});
    if (m.height > 0) command.insert(command.end(), {"--height", std::to_string(m.height)});
    const std::vector<std::string>& set = m.optionSets[std::size_t(first.optionSet)];
    command.insert(command.end(), set.begin(), set.end());
    merged["command"] = command;
    merged["out"] = "..";  // the sweep's folder, from its results/ folder
    merged["truth"] = json::array();
    merged["strategies"] = json::array();
    merged["images"] = json::array();
    std::map<int, std::vector<const SweepJob*>> byGroup;
    int frames = 0;
    json ids = json::array();
    for (const SweepJob* j : jobs) {
        byGroup[j->group].push_back(j);
        ids.push_back(j->id);
        const json& doc = docs.at(j->index);
        if (j->group != 0) continue;
        json truth = doc.at("truth").at(0);
        prefixFiles(truth["files"], "jobs/" + j->id + "/");
        merged["truth"].push_back(std::move(truth));
        ++frames;
    }
    merged["scene"]["frames"] = frames;
    merged["scene"]["first_frame"] = 0;
    std::vector<ClassTally> tallies;
    bool pass = true;
    for (const auto& [group, groupJobs] : byGroup) {
        const json& head = docs.at(groupJobs.front()->index);
        for (std::size_t s = 0; s < head.at("strategies").size(); ++s) {
            json strategy = head.at("strategies")[s];
            strategy["frames"] = json::array();
            strategy["reproduce"] = "";
            bool kept = true;
            std::vector<double> meanAbs;
            for (const SweepJob* j : groupJobs) {
                const json& own = docs.at(j->index).at("strategies").at(s);
                json frame = own.at("frames").at(0);
                prefixFiles(frame["files"], "jobs/" + j->id + "/");
                kept = kept && frame["verdict"]["pass"].get<bool>();
                meanAbs.push_back(figureValue(frame["error"]["mean_abs"]));
                if (strategy["reproduce"] == "" && own.at("reproduce") != "")
                    strategy["reproduce"] = own.at("reproduce");
                strategy["frames"].push_back(std::move(frame));
            }
            const Popping p = popping(meanAbs);
            strategy["popping"] = {{"max", figureJson(p.max)}, {"mean", figureJson(p.mean)}};
            strategy["pass"] = kept;
            const ToleranceClass kind =
                toleranceKindNamed(strategy["tolerance_class"]["kind"].get<std::string>());
            strategy["result"] = resultWord(kind, kept);
            tallies.push_back({kind, strategy["class"], kept});
            pass = pass && kept;
            merged["strategies"].push_back(std::move(strategy));
        }
    }
    merged["classes"] = classesJson(tallies);
    merged["pass"] = pass;
    merged["exit_code"] = pass ? 0 : 3;
    merged["sweep"] = {{"name", m.name}, {"jobs", ids}};
    return merged;
}

// Every file a merged document names, checked before anything is written: inside the sweep's
// folder (a job's results may have been edited: scenes/input_file.h) and there.
void checkFiles(const json& merged, const SweepCommandOptions& o) {
    const auto check = [&](const json& files) {
        for (const auto& [role, name] : files.items()) {
            const fs::path file = containedPath(o.out / name.get<std::string>(), o.out,
                                                "the merged results", role + " image");
            if (!fs::is_regular_file(file))
                throw InputError(strprintf("%s is missing: run its job's shard again",
                                           (o.out / name.get<std::string>()).c_str()));
        }
    };
    for (const json& t : merged.at("truth")) check(t.at("files"));
    for (const json& s : merged.at("strategies"))
        for (const json& f : s.at("frames")) check(f.at("files"));
}

// The CSV of every job, in job order, a job column first.
std::string mergedCsv(const SweepCommandOptions& o, const std::vector<SweepJob>& jobs) {
    std::string csv;
    for (const SweepJob& j : jobs) {
        const fs::path file = jobsFolder(o) / (j.id + ".csv");
        if (!fs::exists(fs::symlink_status(file)))
            throw InputError("job " + j.id + " has no CSV: run its shard again");
        std::istringstream in(
            readInputFile(containedPath(file, o.out, o.out.string(), "job's CSV"), "job's CSV"));
        std::string line;
        for (bool header = true; std::getline(in, line); header = false) {
            if (header) {
                if (csv.empty()) csv = "job," + line + "\n";
                continue;
            }
            csv += j.id + "," + line + "\n";
        }
    }
    return csv;
}

}  // namespace

int runSweep(const SweepCommandOptions& o, const ValidateArgsCheck& check, std::ostream& out) {
    const SweepManifest m = readSweepManifest(o.manifest, check);
    const std::vector<SweepJob> jobs = expandJobs(m);
    std::error_code ec;
    fs::create_directories(o.out, ec);
    if (ec) throw InputError("--out " + o.out.string() + ": " + ec.message());
    checkSweepFolder(o);
    claimFolder(m, o);
    fs::create_directories(jobsFolder(o), ec);
    if (ec) throw InputError("--out " + o.out.string() + ": " + ec.message());
    std::vector<const SweepJob*> mine;
    for (const SweepJob& j : jobs)
        if (!o.shard || inShard(j.index, *o.shard)) mine.push_back(&j);
    out << strprintf(
        "sweep %s: %zu jobs%s; %zu to run here\n", m.name.c_str(), jobs.size(),
        o.shard ? strprintf(", shard %d of %d", o.shard->first, o.shard->second).c_str() : "",
        mine.size());
    int broken = 0, failed = 0, done = 0;
    for (const SweepJob* j : mine) {
        ++done;
        if (const std::optional<json> doc = jobResults(o, *j)) {
            out << strprintf("[%d/%zu] %s: done before (%s)\n", done, mine.size(), j->id.c_str(),
                             (*doc)["pass"].get<bool>() ? "pass" : "fail");
            failed += !(*doc)["pass"].get<bool>();
            continue;
        }
        const auto start = std::chrono::steady_clock::now();
        const int code = runJob(o, *j);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const bool ran = (code == 0 || code == 3) && fs::exists(resultsOf(o, *j));
        out << strprintf("[%d/%zu] %s: %s (%.1f s)\n", done, mine.size(), j->id.c_str(),
                         !ran ? strprintf("did not finish (exit %d), see %s", code,
                                          (jobsFolder(o) / (j->id + ".log")).c_str())
                                    .c_str()
                         : code == 0 ? "pass"
                                     : "fail",
                         seconds);
        out.flush();
        broken += !ran;
        failed += ran && code == 3;
    }
    if (broken > 0)
        throw std::runtime_error(strprintf("%d job(s) did not finish (their logs are named above); "
                                           "run the same command again to run them (the "
                                           "finished ones are kept)",
                                           broken));
    if (!o.shard) return runSweepMerge(o, check, out);
    // The verdict is the merge's: a shard whose jobs all ran ends well, so that a scheduler
    // starts the merge after it (Slurm's afterok), and says how many strategies failed.
    out << strprintf("shard %d of %d done (%d job(s) with a strategy over its bound); when every "
                     "shard is: oitref sweep merge %s --out %s\n",
                     o.shard->first, o.shard->second, failed, o.manifest.c_str(), o.out.c_str());
    return 0;
}

int runSweepMerge(const SweepCommandOptions& o, const ValidateArgsCheck& check, std::ostream& out) {
    const SweepManifest m = readSweepManifest(o.manifest, check);
    if (fs::is_directory(o.out)) checkSweepFolder(o);
    if (fs::exists(o.out / "manifest.json")) claimFolder(m, o);
    const std::vector<SweepJob> jobs = expandJobs(m);
    std::map<int, json> docs;
    std::vector<std::string> missing;
    for (const SweepJob& j : jobs)
        if (std::optional<json> doc = jobResults(o, j))
            docs.emplace(j.index, std::move(*doc));
        else
            missing.push_back(j.id);
    if (!missing.empty()) {
        std::string which;
        for (std::size_t k = 0; k < missing.size() && k < 10; ++k) which += " " + missing[k];
        throw InputError(strprintf(
            "%zu of %zu jobs of %s have no results in %s:%s%s; run their "
            "shards again (oitref sweep %s --out %s [--shard i/n]): a shard "
            "runs only its jobs without results",
            missing.size(), jobs.size(), m.name.c_str(), jobsFolder(o).c_str(), which.c_str(),
            missing.size() > 10 ? " ..." : "", o.manifest.c_str(), o.out.c_str()));
    }
    // Every job by the same build: results of two builds may differ in any figure.
    for (const auto& [index, doc] : docs)
        if (doc.value("build", json()) != docs.begin()->second.value("build", json()))
            throw InputError(strprintf("job %s ran on oitref %s, job %s on %s: merge the results "
                                       "of one build",
                                       jobs[std::size_t(index)].id.c_str(),
                                       doc.value("build", json()).dump().c_str(),
                                       jobs[std::size_t(docs.begin()->first)].id.c_str(),
                                       docs.begin()->second.value("build", json()).dump().c_str()));
    // One results document per scene and option set, in manifest order; all of them built and
    // their files checked before any is written.
    std::map<std::pair<std::size_t, int>, std::vector<const SweepJob*>> groups;
    for (const SweepJob& j : jobs) {
        groups[{std::size_t(j.sceneIndex), j.optionSet}].push_back(&j);
    }
    const fs::path folder = o.out / "results";
    std::vector<fs::path> files;
    json summary = {{"schema", "oitref-sweep"},
                    {"schema_version", 1},
                    {"manifest", m.source},
                    {"jobs", jobs.size()},
                    {"results", json::array()}};
    bool pass = true;
    std::vector<std::tuple<fs::path, json, int>> results;  // file, document, option set
    const int sceneDigits = std::max(2, int(std::to_string(m.scenes.size() - 1).size()));
    for (const auto& [key, groupJobs] : groups) {
        json merged;
        try {
            merged = mergeGroup(m, groupJobs, docs);
        } catch (const std::exception& e) {  // a malformed key, or a word for a figure
            throw InputError(strprintf("the results of job %s or a job beside it are not "
                                       "well-formed: %s",
                                       groupJobs.front()->id.c_str(), e.what()));
        }
        checkFiles(merged, o);
        results.emplace_back(folder /
                                 strprintf("%0*zu-o%d.json", sceneDigits, key.first, key.second),
                             std::move(merged), key.second);
    }
    // Nothing is written while any file would replace one the merge read (a job's results
    // linked in under a name the merge writes).
    for (const auto& [file, merged, optionSet] : results) checkNotAnInput(file, "the merge's");
    for (const char* name : {"results.csv", "sweep.json", "report.html"})
        checkNotAnInput(o.out / name, "the merge's");
    fs::create_directories(folder);
    for (const auto& [file, merged, optionSet] : results) {
        writeTextFile(file, merged.dump(2) + "\n");
        files.push_back(file);
        pass = pass && merged["pass"].get<bool>();
        summary["results"].push_back({{"file", fs::relative(file, o.out).string()},
                                      {"scene", merged["scene"]["spec"]},
                                      {"options", m.optionSets[std::size_t(optionSet)]},
                                      {"pass", merged["pass"]}});
    }
    summary["pass"] = pass;
    writeTextFile(o.out / "results.csv", mergedCsv(o, jobs));
    writeTextFile(o.out / "sweep.json", summary.dump(2) + "\n");
    if (o.report) {
        // The merged documents name images in the jobs' folders: the report reads them there.
        allowInputRoot(o.out);
        ReportCommandOptions report;
        report.results = files;
        report.out = o.out / "report.html";
        report.title = "oitref sweep " + m.name;
        runReport(report, out);
    }
    out << strprintf("merged %zu jobs of %s into %zu results in %s: %s\n", jobs.size(),
                     m.name.c_str(), files.size(), folder.c_str(), pass ? "pass" : "FAIL");
    return pass ? 0 : 3;
}

}  // namespace oitref
