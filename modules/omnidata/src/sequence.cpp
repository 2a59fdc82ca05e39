// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The Multi-FoV sequence layout (Zhang et al., ICRA 2016): reader (also of omni_sim's older layout) and writer.
#include "precomp.hpp"
#include <opencv2/core/utils/filesystem.hpp>
#include <opencv2/imgcodecs.hpp>
#include <iomanip>
#include <map>

namespace cv {
namespace omnidata {

namespace fs = cv::utils::fs;

namespace {

/** Rows of a whitespace-separated numeric text file with an optional non-numeric last column. */
struct TextRow {
    int line;
    std::vector<double> numbers;
    std::string tail;  // a trailing non-numeric entry (image path), if any
};

std::vector<TextRow> readRows(const std::string& path, size_t numbers, bool withTail) {
    std::vector<TextRow> rows;
    detail::forEachDataLine(path, "OmniSequence", [&](int lineNo, const std::string& line) {
        std::istringstream ss(line);
        std::vector<std::string> tokens;
        std::string tok;
        while (ss >> tok) tokens.push_back(tok);
        const size_t expected = numbers + (withTail ? 1 : 0);
        if (tokens.size() != expected)
            CV_Error_(Error::StsParseError,
                      ("%s:%d: expected %d columns, got %d", path.c_str(), lineNo, (int)expected, (int)tokens.size()));
        TextRow row{lineNo, {}, withTail ? tokens.back() : std::string()};
        for (size_t i = 0; i < numbers; ++i)
            row.numbers.push_back(detail::parseNumber(tokens[i], path, lineNo, (int)i + 1));
        // the upper bound before the ids are cast to int (a larger one was undefined; found by fuzz_omnidata_multifov)
        if (row.numbers[0] != std::floor(row.numbers[0]) || row.numbers[0] < 0 || row.numbers[0] > 99999999)
            CV_Error_(Error::StsParseError,
                      ("%s:%d: id '%s' is not an integer from 0 to 99999999", path.c_str(), lineNo, tokens[0].c_str()));
        rows.push_back(row);
    });
    return rows;
}

void addNote(OmniSequence& seq, const std::string& note) {
    seq.layoutNote += (seq.layoutNote.empty() ? "" : ", ") + note;
}

/** calib_results.txt (OCamCalib, with the inverse polynomial) in preference, else info/intrinsics.txt in the
Multi-FoV layout or, from omni_sim before issue #16, in the OCamCalib layout. */
void readCamera(OmniSequence& seq) {
    const std::string ocam = fs::join(seq.folder, "calib_results.txt");
    const std::string intrinsics = fs::join(seq.folder, "info/intrinsics.txt");
    const bool haveIntrinsics = fs::exists(intrinsics);
    const bool multiFov = haveIntrinsics && isMultiFovIntrinsics(intrinsics);
    if (haveIntrinsics && !multiFov) addNote(seq, "info/intrinsics.txt is in the OCamCalib layout");
    if (fs::exists(ocam)) {
        seq.calibrationFile = ocam;
        seq.camera = makePtr<PolynomialCamera>(PolynomialCamera::readOCamCalib(ocam));
    } else if (haveIntrinsics) {
        seq.calibrationFile = intrinsics;
        seq.camera = makePtr<PolynomialCamera>(multiFov ? readMultiFovIntrinsics(intrinsics)
                                                        : PolynomialCamera::readOCamCalib(intrinsics));
    }
}

}  // namespace

OmniSequence OmniSequence::open(const std::string& folder) {
    if (!fs::isDirectory(folder)) CV_Error_(Error::StsBadArg, ("sequence folder '%s' does not exist", folder.c_str()));
    OmniSequence seq;
    seq.folder = folder;
    const std::string images = fs::join(folder, "info/images.txt"), gt = fs::join(folder, "info/groundtruth.txt");
    if (!fs::exists(images) && !fs::exists(gt))
        CV_Error_(Error::StsBadArg, ("'%s' is not a Multi-FoV sequence: neither info/images.txt nor "
                                     "info/groundtruth.txt exists",
                                     folder.c_str()));
    std::map<int, size_t> byId;
    if (fs::exists(images)) {
        for (const TextRow& r : readRows(images, 2, true)) {
            SequenceFrame f;
            f.id = (int)r.numbers[0];
            f.t = r.numbers[1];
            // Paths are relative to data/ in the Multi-FoV files; accept bare names under data/img too.
            const std::string inData = fs::join(fs::join(folder, "data"), r.tail);
            f.image = fs::exists(inData) || r.tail.find('/') != std::string::npos
                          ? inData
                          : fs::join(fs::join(folder, "data/img"), r.tail);
            if (byId.count(f.id))
                CV_Error_(Error::StsParseError, ("%s:%d: duplicate id %d", images.c_str(), r.line, f.id));
            if (!seq.frames.empty() && !(f.t > seq.frames.back().t))
                CV_Error_(Error::StsParseError, ("%s:%d: timestamp %g does not increase", images.c_str(), r.line, f.t));
            byId[f.id] = seq.frames.size();
            seq.frames.push_back(f);
        }
    }
    if (fs::exists(gt)) {
        const bool haveImages = !seq.frames.empty();
        std::map<int, bool> seen;
        for (const TextRow& r : readRows(gt, 8, false)) {
            const int id = (int)r.numbers[0];
            if (seen[id]) CV_Error_(Error::StsParseError, ("%s:%d: duplicate id %d", gt.c_str(), r.line, id));
            seen[id] = true;
            const Quatd q(r.numbers[7], r.numbers[4], r.numbers[5], r.numbers[6]);
            if (q.norm() < 1e-9) CV_Error_(Error::StsParseError, ("%s:%d: quaternion is zero", gt.c_str(), r.line));
            StampedPose p;
            p.position = Vec3d(r.numbers[1], r.numbers[2], r.numbers[3]);
            p.orientation = q.normalize();
            if (haveImages) {
                auto it = byId.find(id);
                if (it == byId.end()) continue;  // pose of a frame without image (dropped)
                SequenceFrame& f = seq.frames[it->second];
                p.t = f.t;
                f.pose = p;
                f.hasPose = true;
            } else {
                SequenceFrame f;
                f.id = id;
                f.hasPose = true;
                f.pose = p;
                const std::string image = fs::join(folder, format("data/img/img%04d_0.png", id));
                if (fs::exists(image)) f.image = image;  // a download without info/images.txt
                seq.frames.push_back(f);
            }
        }
    }
    // Timestamps of ground-truth-only sequences come from stamped_groundtruth.txt when we wrote it.
    const std::string stamped = fs::join(folder, "stamped_groundtruth.txt");
    if (fs::exists(stamped) && !fs::exists(images)) {
        const Trajectory st = readTrajectory(stamped);
        if (st.size() != seq.frames.size())
            CV_Error_(Error::StsParseError, ("%s: %d poses but info/groundtruth.txt has %d", stamped.c_str(),
                                             (int)st.size(), (int)seq.frames.size()));
        for (size_t i = 0; i < st.size(); ++i) seq.frames[i].t = seq.frames[i].pose.t = st[i].t;
    }
    readCamera(seq);
    for (SequenceFrame& f : seq.frames) {
        const std::string depth = fs::join(folder, format("data/depth/img%04d_0.depth", f.id));
        if (fs::exists(depth)) f.depth = depth;
    }
    const std::string mask = fs::join(folder, "info/mask.png");
    if (fs::exists(mask)) {
        seq.mask = imread(mask, IMREAD_GRAYSCALE);
        if (seq.mask.empty()) CV_Error_(Error::StsParseError, ("cannot read mask '%s'", mask.c_str()));
    }
    const std::string imu = fs::join(folder, "imu0/data.csv");
    if (fs::exists(imu)) seq.imuCsv = imu;
    const std::string wheels = fs::join(folder, "wheels0/data.csv");
    if (fs::exists(wheels)) seq.wheelCsv = wheels;
    const std::string imuYaml = fs::join(folder, "imu0/sensor.yaml");
    if (fs::exists(imuYaml)) seq.imuYaml = imuYaml;
    const std::string cameraYaml = fs::join(folder, "cam0/sensor.yaml");
    if (fs::exists(cameraYaml)) seq.cameraYaml = cameraYaml;
    if (!seq.frames.empty() && seq.frames.front().id == 0) addNote(seq, "frame ids start at 0");
    if (!seq.layoutNote.empty())
        seq.layoutNote = "'" + folder + "' is in omni_sim's layout before issue #16 (" + seq.layoutNote +
                         "), not the Multi-FoV layout; read anyway";
    return seq;
}

Mat OmniSequence::depth(size_t index) const {
    if (index >= frames.size())
        CV_Error_(Error::StsBadArg, ("OmniSequence::depth: index %d out of %d frames", (int)index, (int)frames.size()));
    const std::string& path = frames[index].depth;
    if (path.empty()) CV_Error_(Error::StsBadArg, ("OmniSequence::depth: frame %d has no depth map", frames[index].id));
    Mat depth;
    detail::forEachDataLine(path, "OmniSequence::depth", [&](int lineNo, const std::string& line) {
        std::istringstream ss(line);
        std::vector<float> row;
        std::string token;
        while (ss >> token) row.push_back((float)detail::parseNumber(token, path, lineNo, (int)row.size() + 1));
        if (!depth.empty() && (int)row.size() != depth.cols)
            CV_Error_(Error::StsParseError,
                      ("%s:%d: %d values, the first row has %d", path.c_str(), lineNo, (int)row.size(), depth.cols));
        depth.push_back(Mat(row).reshape(1, 1));
    });
    if (camera && depth.size() != camera->imageSize())
        CV_Error_(Error::StsParseError,
                  ("%s: depth map is %d x %d, the camera's image %d x %d", path.c_str(), depth.cols, depth.rows,
                   camera->imageSize().width, camera->imageSize().height));
    return depth;
}

Mat OmniSequence::image(size_t index, int flags) const {
    if (index >= frames.size())
        CV_Error_(Error::StsBadArg, ("OmniSequence::image: index %d out of %d frames", (int)index, (int)frames.size()));
    Mat img = imread(frames[index].image, flags);
    if (img.empty()) CV_Error_(Error::StsBadArg, ("cannot read image '%s'", frames[index].image.c_str()));
    return img;
}

Trajectory OmniSequence::groundTruth() const {
    Trajectory t;
    for (const SequenceFrame& f : frames)
        if (f.hasPose) t.push_back(f.pose);
    return t;
}

SequenceWriter::SequenceWriter(const std::string& folder) : folder_(folder) {
    if (!fs::isDirectory(folder))
        CV_Error_(Error::StsBadArg, ("SequenceWriter: folder '%s' does not exist", folder.c_str()));
    for (const char* sub : {"data/img", "info"})
        if (!fs::createDirectories(path(sub)))
            CV_Error_(Error::StsError, ("SequenceWriter: cannot create '%s'", path(sub).c_str()));
}

std::string SequenceWriter::path(const std::string& relative) const { return fs::join(folder_, relative); }

void SequenceWriter::addFrame(int id, double t, const StampedPose& pose, const Mat& image, const Mat& depth) {
    if (id < 0) CV_Error_(Error::StsBadArg, ("SequenceWriter::addFrame: id must be >= 0, got %d", id));
    SequenceFrame f;
    f.id = id;
    f.t = t;
    f.hasPose = true;
    f.pose = pose;
    f.pose.t = t;
    if (!image.empty()) {
        f.image = format("img/img%04d_0.png", id);
        if (!imwrite(path("data/" + f.image), image))
            CV_Error_(Error::StsError, ("SequenceWriter: cannot write '%s'", path("data/" + f.image).c_str()));
    }
    if (!depth.empty()) {
        CV_CheckTypeEQ(depth.type(), CV_32F, "SequenceWriter: depth must be CV_32F ray distances");
        fs::createDirectories(path("data/depth"));
        std::ofstream out(path(format("data/depth/img%04d_0.depth", id)));
        out << std::setprecision(6);
        for (int y = 0; y < depth.rows; ++y)
            for (int x = 0; x < depth.cols; ++x) out << depth.at<float>(y, x) << (x + 1 < depth.cols ? ' ' : '\n');
    }
    frames_.push_back(f);
}

void SequenceWriter::finish() {
    bool anyImage = false;
    for (const SequenceFrame& f : frames_) anyImage |= !f.image.empty();
    if (anyImage) {
        std::ofstream out(path("info/images.txt"));
        out << "# id timestamp image_name\n" << std::fixed << std::setprecision(6);
        for (const SequenceFrame& f : frames_)
            if (!f.image.empty()) out << f.id << ' ' << f.t << ' ' << f.image << "\n";
        if (!out) CV_Error(Error::StsError, "SequenceWriter: cannot write info/images.txt");
    }
    std::ofstream gt(path("info/groundtruth.txt"));
    gt << "# id tx ty tz qx qy qz qw (camera to world)\n" << std::setprecision(12);
    Trajectory stamped;
    for (const SequenceFrame& f : frames_) {
        const Quatd& q = f.pose.orientation;
        gt << f.id << ' ' << f.pose.position[0] << ' ' << f.pose.position[1] << ' ' << f.pose.position[2] << ' ' << q.x
           << ' ' << q.y << ' ' << q.z << ' ' << q.w << "\n";
        stamped.push_back(f.pose);
    }
    if (!gt) CV_Error(Error::StsError, "SequenceWriter: cannot write info/groundtruth.txt");
    writeTrajectory(path("stamped_groundtruth.txt"), stamped, "camera (mirror focus) to world, ground truth");
}

}  // namespace omnidata
}  // namespace cv
