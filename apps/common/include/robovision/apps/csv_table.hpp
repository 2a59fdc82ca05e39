// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#ifndef ROBOVISION_APPS_CSV_TABLE_HPP
#define ROBOVISION_APPS_CSV_TABLE_HPP

#include "opencv2/omnieval/trajectory.hpp"
#include <sstream>
#include <string>
#include <vector>

namespace rv {
namespace apps {

class OutputFolder;

/** @brief A CSV table with declared columns: numeric columns first, then text columns (e.g. a state or event
message, quoted if it holds a comma or a quote). Rows are checked against the declaration (StsBadArg). */
class CsvTable {
public:
    /** @brief numericColumns and textColumns name the columns in order; at least one column. */
    CsvTable(std::vector<std::string> numericColumns, std::vector<std::string> textColumns = {});
    /** @brief Adds a row: one value per numeric column (printed with %.9g; non-finite as "nan"), one per text column. */
    void addRow(const std::vector<double>& numbers, const std::vector<std::string>& texts = {});
    /** @brief Rows so far. */
    size_t rows() const { return rows_; }
    /** @brief Header line and rows. */
    std::string text() const;
    /** @brief Writes text() into the output folder atomically. */
    void save(const OutputFolder& out, const std::string& name) const;

private:
    size_t numeric_, texts_, rows_ = 0;
    std::ostringstream body_;
    std::string header_;
};

/** @brief odometry.csv of the apps: t, position, orientation (qx qy qz qw), velocity, position sigmas, valid, and a
state word (e.g. "tracking"). */
class OdometryCsv {
public:
    OdometryCsv();
    /** @brief One row: body pose, world velocity, 1-sigma of the position (metres; 0 if unknown), validity, state. */
    void add(const cv::omnieval::StampedPose& pose, const cv::Vec3d& velocity, const cv::Vec3d& positionSigma,
             bool valid, const std::string& state);
    const CsvTable& table() const { return table_; }

private:
    CsvTable table_;
};

/** @brief timing.csv of the apps: frame, t, one column per stage (milliseconds, "<stage>_ms") and a note (events,
"dropped", ...). */
class TimingCsv {
public:
    /** @brief stages: stage names without the "_ms" suffix, e.g. {"imu_filter", "vo", "controller", "total"}. */
    explicit TimingCsv(const std::vector<std::string>& stages);
    /** @brief One row; stageMs holds one value per stage. */
    void add(long frame, double t, const std::vector<double>& stageMs, const std::string& note = "");
    const CsvTable& table() const { return table_; }

private:
    CsvTable table_;
};

}  // namespace apps
}  // namespace rv

#endif
