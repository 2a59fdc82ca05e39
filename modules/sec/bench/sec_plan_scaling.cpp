// Planner scaling with clutter (issue #14): generated scenes (makeClutteredScene, four objects piled on the
// board, so the plan is the 5-step unstacking plan) of 10..150 objects, several seeds each; prints a Markdown
// table and optionally writes it as CSV and draws the curve (with an earlier CSV, e.g. of the old planner,
// as a second curve).
// Run: sec_plan_scaling [--ontology FILE] [--seeds N] [--repeats R] [--csv OUT] [--before CSV] [--png OUT] [--force]
#include <opencv2/sec.hpp>
#include "bench_util.hpp"
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <robovision/cli.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iterator>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace cv::sec;
namespace cli = rv::cli;

namespace {

using sec_bench::cpuModel;
using sec_bench::median;

const int kObjects[] = {10, 20, 30, 50, 75, 100, 150};
const int kBeyond[] = {200, 300};  // only with --beyond: the cost towards kMaxPlannerObjects
const int kPiled = 4;              // four objects on the board: a 5-step plan
const unsigned kFirstSeed = 11;    // the reference test uses seeds 1-3: the bench reports on other scenes

// CPU time of this thread: on a shared machine it leaves out the time other processes held the core.
double threadCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

struct Row {
    int objects = 0;
    double medianMs = 0, minMs = 0, maxMs = 0;  // wall time over seeds, each seed the median of the repeats
    double cpuMs = 0;                           // CPU time of the planning thread, median as above
    double expanded = 0, stored = 0;            // medians over seeds
    int planLength = 0;                         // of the first seed; "refused" when the planner refused
    std::string status = "ok";
};

Row measure(int objects, const Ontology& ontology, int seeds, int repeats) {
    Row row;
    row.objects = objects;
    std::vector<double> perSeed, perSeedCpu, expanded, stored;
    for (int k = 0; k < seeds; ++k) {
        Scene scene = makeClutteredScene(objects, kPiled, kFirstSeed + (unsigned)k);
        Goal goal = parseGoal("pick_and_place board plate", scene, ontology);
        std::vector<double> times, cpu;
        PlanResult r;
        for (int rep = 0; rep < repeats; ++rep) {
            auto t0 = std::chrono::steady_clock::now();
            const double c0 = threadCpuMs();
            try {
                r = planSec(scene, ontology, goal);
            } catch (const cv::Exception& e) {
                row.status = "refused: " + cli::oneLine(e);
                return row;
            }
            times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
            cpu.push_back(threadCpuMs() - c0);
        }
        if (!r.found()) row.status = r.budgetExhausted ? "budget exhausted" : "no plan";
        perSeed.push_back(median(times));
        perSeedCpu.push_back(median(cpu));
        expanded.push_back((double)r.expandedNodes);
        stored.push_back((double)r.storedNodes);
        if (k == 0) row.planLength = r.found() ? (int)r.plans.front().steps.size() : 0;
    }
    row.medianMs = median(perSeed);
    row.cpuMs = median(perSeedCpu);
    row.minMs = *std::min_element(perSeed.begin(), perSeed.end());
    row.maxMs = *std::max_element(perSeed.begin(), perSeed.end());
    row.expanded = median(expanded);
    row.stored = median(stored);
    return row;
}

std::string toCsv(const std::vector<Row>& rows) {
    std::ostringstream s;
    s << "objects,median_ms,min_ms,max_ms,cpu_ms,expanded,stored,plan_length,status\n";
    for (const Row& r : rows)
        s << r.objects << "," << r.medianMs << "," << r.minMs << "," << r.maxMs << "," << r.cpuMs << "," << r.expanded
          << "," << r.stored << "," << r.planLength << "," << r.status << "\n";
    return s.str();
}

std::vector<Row> fromCsv(const std::string& option, const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::vector<Row> rows;
    std::getline(in, line);
    if (line.compare(0, 8, "objects,") != 0)
        throw cli::BadInput{"option " + option + ": '" + path + "' is not a CSV written by --csv"};
    for (int n = 2; std::getline(in, line); ++n) {
        Row r;
        char status[256] = {0};
        if (std::sscanf(line.c_str(), "%d,%lf,%lf,%lf,%lf,%lf,%lf,%d,%255[^\n]", &r.objects, &r.medianMs, &r.minMs,
                        &r.maxMs, &r.cpuMs, &r.expanded, &r.stored, &r.planLength, status) != 9)
            throw cli::BadInput{"option " + option + ": '" + path + "' line " + std::to_string(n) + ": bad row '" +
                                line + "'"};
        r.status = status;
        rows.push_back(r);
    }
    return rows;
}

// Log-log axes: x objects 10..300, y ms 0.1..10000.
cv::Point toPixel(double objects, double ms, const cv::Rect& plot) {
    double fx = (std::log10(objects) - 1.0) / (std::log10(300.0) - 1.0);
    double fy = (std::log10(std::max(ms, 0.1)) + 1.0) / 5.0;
    return cv::Point(plot.x + (int)std::lround(fx * plot.width),
                     plot.y + plot.height - (int)std::lround(fy * plot.height));
}

// Wall time (thick, with the min-max bar over seeds) or CPU time (thin); rows without a plan are left out.
void drawCurve(cv::Mat& img, const std::vector<Row>& rows, const cv::Rect& plot, const cv::Scalar& colour, bool cpu) {
    cv::Point last(-1, -1);
    for (const Row& r : rows) {
        const double ms = cpu ? r.cpuMs : r.medianMs;
        if (r.status != "ok" || !(ms > 0)) continue;
        cv::Point p = toPixel(r.objects, ms, plot);
        if (!cpu)
            cv::line(img, toPixel(r.objects, r.minMs, plot), toPixel(r.objects, r.maxMs, plot), colour, 1, cv::LINE_AA);
        cv::circle(img, p, cpu ? 2 : 4, colour, cv::FILLED, cv::LINE_AA);
        if (last.x >= 0) cv::line(img, last, p, colour, cpu ? 1 : 2, cv::LINE_AA);
        last = p;
    }
}

cv::Mat drawPlot(const std::vector<Row>& after, const std::vector<Row>& before) {
    cv::Mat img(420, 660, CV_8UC3, cv::Scalar::all(255));
    const cv::Rect plot(70, 30, 540, 330);
    const cv::Scalar grey(200, 200, 200), black(0, 0, 0);
    for (double ms : {0.1, 1.0, 10.0, 100.0, 1000.0, 10000.0}) {
        cv::Point a = toPixel(10, ms, plot), b = toPixel(300, ms, plot);
        cv::line(img, a, b, grey, 1);
        cv::putText(img, cv::format("%g", ms), a + cv::Point(-60, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1,
                    cv::LINE_AA);
    }
    for (int n : {10, 20, 30, 50, 75, 100, 150, 200, 300}) {
        cv::Point a = toPixel(n, 0.1, plot), b = toPixel(n, 10000, plot);
        cv::line(img, a, b, grey, 1);
        cv::putText(img, std::to_string(n), a + cv::Point(-10, 20), cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1,
                    cv::LINE_AA);
    }
    // The goals of issue #14: <= 50 ms at 50 objects, <= 200 ms at 100.
    for (auto goal : {std::make_pair(50.0, 50.0), std::make_pair(100.0, 200.0)})
        cv::drawMarker(img, toPixel(goal.first, goal.second, plot), cv::Scalar(0, 160, 0), cv::MARKER_TRIANGLE_DOWN, 14,
                       2);
    for (bool cpu : {false, true}) {
        drawCurve(img, before, plot, cv::Scalar(40, 40, 220), cpu);
        drawCurve(img, after, plot, cv::Scalar(200, 90, 20), cpu);
    }
    cv::putText(img, "planSec time [ms] vs objects (log-log), 5-step plan", cv::Point(70, 20), cv::FONT_HERSHEY_SIMPLEX,
                0.5, black, 1, cv::LINE_AA);
    cv::putText(img, "blue: now  red: before  green: goals  thick: wall time  thin: CPU time", cv::Point(70, 405),
                cv::FONT_HERSHEY_SIMPLEX, 0.42, black, 1, cv::LINE_AA);
    return img;
}

int run(int argc, char** argv) {
    cli::Args args(
        argc, argv,
        {{"--ontology", true, "ontology YAML (default: the source tree's data/sec/ontology.yml)"},
         {"--seeds", true, "scenes per size (seeds 11, 12, ...), default 5"},
         {"--repeats", true, "runs per scene (median), default 3"},
         {"--csv", true, "also write the table as CSV"},
         {"--before", true, "CSV of an earlier run, drawn as the second curve"},
         {"--png", true, "draw the curve"},
         {"--beyond", false, "also 200 and 300 objects"},
         {"--quick", false, "smoke run: 10 and 20 objects, one seed, one run"},
         {"--from", true, "no measuring: the rows of an earlier --csv (to redraw the --png)"},
         {"--force", false, "overwrite --csv / --png files"}},
        "[--ontology FILE] [--seeds N] [--repeats R] [--csv OUT] [--before CSV] [--png OUT] [--beyond] [--from CSV] "
        "[--quick] [--force]");
    if (args.helpRequested()) {
        std::printf("%s", args.helpText("sec_plan_scaling").c_str());
        return cli::kOk;
    }
    const std::string ontologyPath = args.str("--ontology", std::string(SEC_DEFAULT_DATA_DIR) + "/ontology.yml");
    cli::requireFile("--ontology", ontologyPath);
    const bool quick = args.flag("--quick");
    const int seeds = quick ? 1 : (int)args.integer("--seeds", 5, 1, 100);
    const int repeats = quick ? 1 : (int)args.integer("--repeats", 3, 1, 100);
    std::vector<Row> before;
    if (args.has("--before")) before = fromCsv("--before", cli::requireFile("--before", args.str("--before")).string());
    for (const char* key : {"--csv", "--png"})
        if (args.has(key) && std::ifstream(args.str(key)).good() && !args.flag("--force"))
            throw cli::BadInput{std::string("option ") + key + ": '" + args.str(key) + "' exists (use --force)"};
    const std::vector<Row> earlier = args.has("--from")
                                         ? fromCsv("--from", cli::requireFile("--from", args.str("--from")).string())
                                         : std::vector<Row>();
    Ontology ontology = Ontology::load(ontologyPath);

    std::printf("Machine: nproc %ld, CPU %s, OpenCV %s\n", sysconf(_SC_NPROCESSORS_ONLN), cpuModel().c_str(),
                CV_VERSION);
    std::string command;
    for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
    std::printf("Command: %s\n\n", command.c_str());
    if (args.has("--from"))
        std::printf("Rows read from %s (measured by an earlier run, not by this one).\n\n", args.str("--from").c_str());
    std::printf(
        "Task `pick_and_place board plate`, makeClutteredScene(objects, %d piled, seeds %u..%u), default "
        "PlannerOptions; time: wall time, median over seeds of the median of %d runs (min-max over seeds); CPU: the "
        "planning thread's CPU time, same medians.\n\n",
        kPiled, kFirstSeed, kFirstSeed + seeds - 1, repeats);
    std::printf(
        "| objects | time ms (median) | min-max ms | CPU ms | expanded nodes | stored nodes | plan length | status "
        "|\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    std::vector<int> sizes(std::begin(kObjects), std::end(kObjects));
    if (args.flag("--beyond")) sizes.insert(sizes.end(), std::begin(kBeyond), std::end(kBeyond));
    if (quick) sizes = {10, 20};
    if (args.has("--from")) {
        sizes.clear();
        for (const Row& r : earlier) sizes.push_back(r.objects);
    }
    std::vector<Row> rows;
    for (size_t k = 0; k < sizes.size(); ++k) {
        const int n = sizes[k];
        Row r = args.has("--from") ? earlier[k] : measure(n, ontology, seeds, repeats);
        rows.push_back(r);
        if (r.status.compare(0, 7, "refused") == 0)
            std::printf("| %d | - | - | - | - | - | - | %s |\n", n, r.status.c_str());
        else
            std::printf("| %d | %.2f | %.2f-%.2f | %.2f | %.0f | %.0f | %d | %s |\n", n, r.medianMs, r.minMs, r.maxMs,
                        r.cpuMs, r.expanded, r.stored, r.planLength, r.status.c_str());
        std::fflush(stdout);
    }
    if (args.has("--csv")) cli::writeFileAtomic(args.str("--csv"), toCsv(rows));
    if (args.has("--png") && !cv::imwrite(args.str("--png"), drawPlot(rows, before)))
        throw std::runtime_error("cannot write " + args.str("--png"));
    return cli::kOk;
}

}  // namespace

int main(int argc, char** argv) {
    return cli::runMain("sec_plan_scaling", [&] { return run(argc, argv); });
}
