// Sample: monocular visual odometry (cv::omnivio, thesis 2.2.3) on a folder of omnidirectional images with an
// OCamCalib calibration file; no ground truth needed. Writes the trajectory (rpg format, VO units) and, with
// --tracks, one frame with its feature tracks drawn.
//   omni_vo_folder --images=DIR --calibration=calib_results.txt --out=traj.txt [--fps=30] [--tracks=PNG]
//                  [--tracks-frame=60]
// Images are taken in name order. With an IMU and metric scale: modules/omnivio/tools/omnivo_run.
#include <opencv2/core.hpp>
#include <opencv2/core/utils/filesystem.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/omnicam.hpp>
#include <opencv2/omnieval.hpp>
#include <opencv2/omnivio.hpp>
#include <iostream>
#include <map>

int main(int argc, char** argv) {
    const cv::String keys =
        "{help h       |    | print this help}"
        "{images       |    | folder of omni images (png/jpg), in name order}"
        "{calibration  |    | OCamCalib calib_results.txt of the camera}"
        "{out          |    | trajectory file to write (must not exist)}"
        "{fps          | 30 | frame rate: the timestamps are i / fps}"
        "{tracks       |    | optional PNG: the frame --tracks-frame with its tracks}"
        "{tracks-frame | 60 | which frame --tracks draws}";
    cv::CommandLineParser parser(argc, argv, keys);
    if (parser.has("help")) return parser.printMessage(), 0;
    const std::string images = parser.get<std::string>("images"), calib = parser.get<std::string>("calibration");
    const std::string out = parser.get<std::string>("out"), tracksPng = parser.get<std::string>("tracks");
    const double fps = parser.get<double>("fps");
    const int tracksFrame = parser.get<int>("tracks-frame");
    if (!parser.check() || images.empty() || calib.empty() || out.empty() || !(fps > 0)) {
        std::cerr << "omni_vo_folder: --images, --calibration and --out are required, --fps > 0 (see --help)\n";
        return 2;
    }
    if (cv::utils::fs::exists(out)) {
        std::cerr << "omni_vo_folder: --out " << out << " exists; not overwriting it\n";
        return 2;
    }
    std::vector<cv::String> all, files;  // glob sorts by name
    if (cv::utils::fs::isDirectory(images)) cv::utils::fs::glob(images, "*", all, false, false);
    for (const cv::String& f : all) {
        const std::string ext = f.substr(f.find_last_of('.') + 1);
        if (std::string(" png jpg ").find(" " + ext + " ") != std::string::npos) files.push_back(f);
    }
    if (files.empty()) {
        std::cerr << "omni_vo_folder: --images " << images << " is not a folder of png/jpg images\n";
        return 2;
    }
    try {
        const cv::omnicam::PolynomialCamera camera = cv::omnicam::PolynomialCamera::readOCamCalib(calib);
        cv::omnivio::OmniVisualOdometry vo(camera, cv::omnivio::OmniVoOptions(), camera.validMask());
        cv::omnivio::FeatureTracker drawer(cv::omnivio::FeatureTrackerOptions(), camera.validMask());  // for --tracks
        std::map<int64, std::vector<cv::Point2f>> history;
        cv::omnieval::Trajectory trajectory;
        for (size_t i = 0; i < files.size(); ++i) {
            const cv::Mat image = cv::imread(files[i], cv::IMREAD_GRAYSCALE);
            if (image.empty())
                throw cv::Exception(cv::Error::StsBadArg, "not an image: " + files[i], "main", __FILE__, __LINE__);
            const cv::omnivio::VoFrameResult& r = vo.feedImage(double(i) / fps, image);
            if (r.poseValid) trajectory.push_back(r.pose);
            if (tracksPng.empty() || (int)i > tracksFrame) continue;
            for (const cv::omnivio::TrackedFeature& f : drawer.track(image)) history[f.id].push_back(f.pixel);
            if ((int)i < tracksFrame) continue;
            cv::Mat canvas;
            cv::cvtColor(image, canvas, cv::COLOR_GRAY2BGR);
            for (const cv::omnivio::TrackedFeature& f : drawer.features()) {
                const std::vector<cv::Point2f>& h = history[f.id];
                for (size_t k = 1; k < h.size(); ++k)
                    cv::line(canvas, h[k - 1], h[k], cv::Scalar(0, 200, 255), 1, cv::LINE_AA);
                cv::circle(canvas, f.pixel, 2, cv::Scalar(0, 255, 0), -1, cv::LINE_AA);
            }
            if (!cv::imwrite(tracksPng, canvas)) std::cerr << "omni_vo_folder: cannot write " << tracksPng << "\n";
        }
        if (trajectory.empty()) {
            std::cerr << "omni_vo_folder: the odometry never initialised on " << files.size() << " images\n";
            return 1;
        }
        cv::omnieval::writeTrajectory(out, trajectory, "omni_vo_folder (VO units, first frame = origin)");
        std::cout << trajectory.size() << " poses of " << files.size() << " frames written to " << out << "; cloud of "
                  << vo.cloud().size() << " points\n";
    } catch (const cv::Exception& e) {
        std::cerr << "omni_vo_folder: " << e.err << "\n";
        return 2;
    }
    return 0;
}
