// Denoising quality on colour photos, thesis 2.3.3 protocol, our filter next to the filters users pick
// instead. Prints Markdown tables (see doc/benchmarks.md).
//
// Table 1: Gaussian noise sigma 5 on every channel + salt-and-pepper on one random channel of 4 % of
// the pixels (fixed seeds), PSNR = 20 log10(255 / RMSE) over all channels against the clean image.
// Table 2: Gaussian noise only, sigma 10 and 30, every filter tuned on a small grid (best mean PSNR).
//
// Options:
//   --data DIR          image folder (default $EPF_BENCH_DATA or /usr/share/doc/opencv-doc/examples/data)
//   --images a,b,...    image base names (.jpg or .png), default: the 12 opencv-doc photos of the issue
//   --seed N            base seed (image i uses seed N + i), default 20231
//   --default-d N --default-t T   our default mode (default 9, 20)
//   --thesis-d N  --thesis-t T    thesis mode (default 11, 10: thesis "size/150 but >= 10", made odd)
//   --smooth-k N --smooth-sigma S pre-smoothing of both modes (default 5, 0.3)
//   --grid-d a,b,.. --grid-t a,b,..  grid of our modes for table 2 and --grid (default 3,5,7,9,11,15 / 10,20,30,40,50,80,120,160)
// Peer grids of table 2: median k in {3,5,7}; bilateral d in {5,9,13} x sigma_colour in {20,40,80,110,160} x
// sigma_space in {2,3,5} (widened from {5,9} x {3,5} when the best settings sat on those ends).
//   --grid              also print the mean PSNR of both modes over the grid on the table-1 protocol
//   --no-table2         skip table 2
//   --out DIR           write before/after PNG crops there
//   --quick             first image only, small grids (smoke test)
#include "bench_util.hpp"
#include "epf_noise_protocol.hpp"

#include <opencv2/epf/edge_preserving_filter.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>
#include <opencv2/ximgproc/edgepreserving_filter.hpp>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>

namespace fs = std::filesystem;
using namespace epf_bench;

namespace {

struct Image {
    std::string name;
    cv::Mat clean;
};

/** One denoiser of the comparison: a name for the table and the call. */
struct Method {
    std::string name;
    std::function<void(const cv::Mat&, cv::Mat&)> run;
};

struct EpfSetting {
    int d;
    double t;
};

const std::vector<std::string> kIssueImages = {"baboon", "fruits",  "building", "butterfly",
                                               "home",   "orange",  "apple",    "messi5",
                                               "board",  "aero1",   "leuvenA",  "squirrel_cls"};

std::vector<Image> loadImages(const std::string& dir, const std::vector<std::string>& names) {
    if (!fs::is_directory(dir))
        throw UsageError{"image folder '" + dir + "' does not exist (install opencv-doc or pass --data DIR)"};
    std::vector<Image> images;
    for (const std::string& name : names) {
        cv::Mat img;
        for (const char* ext : {".jpg", ".png"}) {
            const fs::path p = fs::path(dir) / (name + ext);
            if (fs::exists(p)) img = cv::imread(p.string(), cv::IMREAD_COLOR);
            if (!img.empty()) break;
        }
        if (img.empty()) throw UsageError{"cannot read image '" + name + "' (.jpg/.png) in " + dir};
        images.push_back({name, img});
    }
    return images;
}

cv::epf::EdgePreservingParams epfParams(const Options& o, int mode, int d, double t) {
    cv::epf::EdgePreservingParams p;
    p.mode = mode;
    p.windowSize = {d};
    p.threshold = t;
    p.smoothingKernel = o.integer("--smooth-k", 5);
    p.smoothingSigma = o.real("--smooth-sigma", 0.3);
    return p;
}

Method epfMethod(const Options& o, int mode, int d, double t) {
    const std::string label = mode == cv::epf::EPF_MODE_THESIS ? "epf thesis" : "epf default";
    const cv::epf::EdgePreservingParams p = epfParams(o, mode, d, t);
    return {label + " (" + std::to_string(d) + "," + fmt(t, 0) + ")",
            [p](const cv::Mat& in, cv::Mat& out) { cv::epf::edgePreservingFilter(in, out, p); }};
}

std::vector<Method> table1Methods(const Options& o) {
    return {
        {"noisy", [](const cv::Mat& in, cv::Mat& out) { in.copyTo(out); }},
        {"median 3x3", [](const cv::Mat& in, cv::Mat& out) { cv::medianBlur(in, out, 3); }},
        {"bilateral(9,110,5)", [](const cv::Mat& in, cv::Mat& out) { cv::bilateralFilter(in, out, 9, 110, 5); }},
        {"NLM(7,7,7,21)",
         [](const cv::Mat& in, cv::Mat& out) { cv::fastNlMeansDenoisingColored(in, out, 7, 7, 7, 21); }},
        {"Gaussian 5x5 s2", [](const cv::Mat& in, cv::Mat& out) { cv::GaussianBlur(in, out, {5, 5}, 2); }},
        {"ximgproc(9,20)",
         [](const cv::Mat& in, cv::Mat& out) { cv::ximgproc::edgePreservingFilter(in, out, 9, 20); }},
        epfMethod(o, cv::epf::EPF_MODE_THESIS, o.integer("--thesis-d", 11), o.real("--thesis-t", 10)),
        epfMethod(o, cv::epf::EPF_MODE_THESIS, 5, 50),  // best thesis-mode setting of the --grid table
        epfMethod(o, cv::epf::EPF_MODE_DEFAULT, 5, 20),
        epfMethod(o, cv::epf::EPF_MODE_DEFAULT, o.integer("--default-d", 9), o.real("--default-t", 20)),
    };
}

/** Side-by-side crops (clean | noisy | median | bilateral | epf thesis at the thesis setting | epf default
    rows) with labels, 2x enlarged. */
void saveCrops(const fs::path& file, const cv::Mat& clean, const std::vector<cv::Mat>& results,
               const std::vector<Method>& methods) {
    const int side = std::min({128, clean.rows, clean.cols});
    const cv::Rect roi((clean.cols - side) / 2, (clean.rows - side) / 2, side, side);
    std::vector<cv::Mat> tiles;
    auto addTile = [&](const cv::Mat& img, const std::string& label) {
        cv::Mat tile;
        cv::resize(img(roi), tile, {2 * side, 2 * side}, 0, 0, cv::INTER_NEAREST);
        cv::putText(tile, label, {6, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0}, 3);
        cv::putText(tile, label, {6, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {255, 255, 255}, 1);
        tiles.push_back(tile);
    };
    addTile(clean, "clean");
    for (size_t m = 0; m < methods.size(); ++m) {
        const std::string& n = methods[m].name;
        const bool shown = n == "noisy" || n.rfind("median", 0) == 0 || n.rfind("bilateral", 0) == 0 ||
                           n.rfind("epf default", 0) == 0 || n.rfind("epf thesis (11", 0) == 0;
        if (shown)
            addTile(results[m], n + " " + fmt(epf_protocol::psnr(clean, results[m]), 2) + " dB");
    }
    cv::Mat strip;
    cv::hconcat(tiles, strip);
    cv::imwrite(file.string(), strip);
}

void printTable1(const Options& o, const std::vector<Image>& images, uint64_t seed) {
    const std::vector<Method> methods = table1Methods(o);
    std::vector<std::string> header = {"image"};
    for (const Method& m : methods) header.push_back(m.name);
    Table table(header);
    std::vector<double> sums(methods.size(), 0.0);
    auto isOurs = [&](size_t m) { return methods[m].name.rfind("epf default", 0) == 0; };
    std::vector<int> best(methods.size(), 0);  // images where our row beats every filter that is not ours
    const std::string out = o.str("--out", "");
    for (size_t i = 0; i < images.size(); ++i) {
        const cv::Mat noisy = epf_protocol::addThesisNoise(images[i].clean, seed + i);
        std::vector<std::string> row = {images[i].name + " " + std::to_string(images[i].clean.cols) + "x" +
                                        std::to_string(images[i].clean.rows)};
        std::vector<cv::Mat> results(methods.size());
        std::vector<double> p(methods.size());
        double bestOther = -1e9;
        for (size_t m = 0; m < methods.size(); ++m) {
            methods[m].run(noisy, results[m]);
            p[m] = epf_protocol::psnr(images[i].clean, results[m]);
            sums[m] += p[m];
            row.push_back(fmt(p[m], 2));
            if (!isOurs(m)) bestOther = std::max(bestOther, p[m]);
        }
        for (size_t m = 0; m < methods.size(); ++m)
            if (isOurs(m) && p[m] > bestOther) ++best[m];
        table.add(row);
        if (!out.empty()) saveCrops(fs::path(out) / (images[i].name + "_crops.png"), images[i].clean, results, methods);
    }
    std::vector<std::string> mean = {"**mean**"};
    for (double s : sums) mean.push_back("**" + fmt(s / images.size(), 2) + "**");
    table.add(mean);
    std::cout << "### Thesis 2.3.3 protocol (Gaussian sigma 5 + s&p on one channel of 4 % of pixels), PSNR [dB]\n\n";
    table.print(std::cout);
    std::cout << "\n";
    for (size_t m = 0; m < methods.size(); ++m)
        if (isOurs(m))
            std::cout << methods[m].name << " beats every other filter (strictly higher PSNR) on " << best[m] << " of "
                      << images.size() << " images.\n";
    std::cout << "\n";
}

/** Mean PSNR over images of every setting of a parameter grid; the images are corrupted once. */
struct GridResult {
    std::string setting;
    double meanPsnr;
};

GridResult bestOf(const std::vector<Method>& settings, const std::vector<Image>& images,
                  const std::vector<cv::Mat>& noisy) {
    GridResult best{"", -1e9};
    for (const Method& s : settings) {
        double sum = 0;
        cv::Mat out;
        for (size_t i = 0; i < images.size(); ++i) {
            s.run(noisy[i], out);
            sum += epf_protocol::psnr(images[i].clean, out);
        }
        if (sum / images.size() > best.meanPsnr) best = {s.name, sum / images.size()};
    }
    return best;
}

std::vector<Method> epfGrid(const Options& o, int mode) {
    std::vector<Method> grid;
    const bool quick = o.flag("--quick");
    for (int d : o.intList("--grid-d", quick ? std::vector<int>{9} : std::vector<int>{3, 5, 7, 9, 11, 15}))
        for (double t : o.realList("--grid-t", quick ? std::vector<double>{20} : std::vector<double>{10, 20, 30, 40, 50, 80, 120, 160}))
            grid.push_back(epfMethod(o, mode, d, t));
    return grid;
}

std::vector<Method> medianGrid(bool quick) {
    std::vector<Method> grid;
    for (int k : quick ? std::vector<int>{3} : std::vector<int>{3, 5, 7})
        grid.push_back({"k=" + std::to_string(k), [k](const cv::Mat& in, cv::Mat& out) { cv::medianBlur(in, out, k); }});
    return grid;
}

std::vector<Method> bilateralGrid(bool quick) {
    std::vector<Method> grid;
    for (int d : quick ? std::vector<int>{9} : std::vector<int>{5, 9, 13})
        for (double sc : quick ? std::vector<double>{110} : std::vector<double>{20, 40, 80, 110, 160})
            for (double ss : quick ? std::vector<double>{5} : std::vector<double>{2, 3, 5})
                grid.push_back({"d=" + std::to_string(d) + " sc=" + fmt(sc, 0) + " ss=" + fmt(ss, 0),
                                [d, sc, ss](const cv::Mat& in, cv::Mat& out) { cv::bilateralFilter(in, out, d, sc, ss); }});
    return grid;
}

void printTable2(const Options& o, const std::vector<Image>& images, uint64_t seed) {
    const bool quick = o.flag("--quick");
    Table table({"Gaussian sigma", "noisy", "median (best k)", "bilateral (best)", "epf thesis (best d,t)",
                 "epf default (best d,t)", "thesis Table 2.7 EPF"});
    const std::vector<std::pair<double, std::string>> sigmas = {{10, "30.7"}, {30, "23.0"}};
    for (const auto& [sigma, thesisValue] : sigmas) {
        std::vector<cv::Mat> noisy;
        for (size_t i = 0; i < images.size(); ++i)
            noisy.push_back(epf_protocol::addThesisNoise(images[i].clean, seed + 1000 * uint64_t(sigma) + i, sigma, 0.0));
        const Method identity{"", [](const cv::Mat& in, cv::Mat& out) { in.copyTo(out); }};
        const GridResult none = bestOf({identity}, images, noisy);
        const GridResult med = bestOf(medianGrid(quick), images, noisy);
        const GridResult bil = bestOf(bilateralGrid(quick), images, noisy);
        const GridResult th = bestOf(epfGrid(o, cv::epf::EPF_MODE_THESIS), images, noisy);
        const GridResult de = bestOf(epfGrid(o, cv::epf::EPF_MODE_DEFAULT), images, noisy);
        table.add({fmt(sigma, 0), fmt(none.meanPsnr, 2), fmt(med.meanPsnr, 2) + " (" + med.setting + ")",
                   fmt(bil.meanPsnr, 2) + " (" + bil.setting + ")", fmt(th.meanPsnr, 2) + " " + th.setting,
                   fmt(de.meanPsnr, 2) + " " + de.setting, thesisValue});
    }
    std::cout << "### Gaussian noise only, mean PSNR [dB] over " << images.size()
              << " images, each filter at its best grid setting\n\n";
    table.print(std::cout);
    std::cout << "\nThesis Table 2.7 was measured on the Berkeley data set, not on these images.\n\n";
}

/** Mean PSNR of both modes over the d x t grid on the table-1 protocol, for tuning. */
void printGrid(const Options& o, const std::vector<Image>& images, uint64_t seed) {
    std::vector<cv::Mat> noisy;
    for (size_t i = 0; i < images.size(); ++i) noisy.push_back(epf_protocol::addThesisNoise(images[i].clean, seed + i));
    const std::vector<int> ds = o.intList("--grid-d", {3, 5, 7, 9, 11, 15});
    const std::vector<double> ts = o.realList("--grid-t", {10, 20, 30, 40, 50, 80, 120, 160});
    for (int mode : {cv::epf::EPF_MODE_THESIS, cv::epf::EPF_MODE_DEFAULT}) {
        std::vector<std::string> header = {mode == cv::epf::EPF_MODE_THESIS ? "thesis d \\ t" : "default d \\ t"};
        for (double t : ts) header.push_back(fmt(t, 0));
        Table table(header);
        for (int d : ds) {
            std::vector<std::string> row = {std::to_string(d)};
            for (double t : ts) row.push_back(fmt(bestOf({epfMethod(o, mode, d, t)}, images, noisy).meanPsnr, 2));
            table.add(row);
        }
        std::cout << "### Tuning grid, thesis 2.3.3 protocol, mean PSNR [dB]\n\n";
        table.print(std::cout);
        std::cout << "\n";
    }
}

int run(int argc, char** argv) {
    const Options o(argc, argv,
                    {"--data", "--images", "--seed", "--default-d", "--default-t", "--thesis-d", "--thesis-t",
                     "--smooth-k", "--smooth-sigma", "--grid-d", "--grid-t", "--out"},
                    {"--grid", "--no-table2", "--quick"});
    const char* env = std::getenv("EPF_BENCH_DATA");
    const std::string dir = o.str("--data", env ? env : "/usr/share/doc/opencv-doc/examples/data");
    std::vector<std::string> names = kIssueImages;
    if (o.has("--images")) {
        names.clear();
        std::stringstream ss(o.str("--images", ""));
        for (std::string n; std::getline(ss, n, ',');) names.push_back(n);
    }
    if (o.flag("--quick")) names.resize(1);
    const std::vector<Image> images = loadImages(dir, names);
    const uint64_t seed = uint64_t(o.integer("--seed", 20231));
    if (o.has("--out")) fs::create_directories(o.str("--out", ""));

    printPreamble(std::cout, o);
    std::cout << "Images from " << dir << ", seed " << seed << ".\n\n";
    printTable1(o, images, seed);
    if (o.flag("--grid")) printGrid(o, images, seed);
    if (!o.flag("--no-table2")) printTable2(o, images, seed);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return runMain("epf_quality_2d", argc, argv, run);
}
