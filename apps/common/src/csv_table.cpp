// This file is part of the RoboVision project (OpenCV-contrib-style modules).
#include "robovision/apps/csv_table.hpp"
#include "robovision/apps/output_folder.hpp"

#include <cmath>
#include <cstdio>

namespace rv {
namespace apps {

namespace {

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) {
        if (c == '"') q += '"';
        q += c == '\n' ? ' ' : c;
    }
    return q + "\"";
}

std::vector<std::string> withSuffix(const std::vector<std::string>& names, const std::string& suffix) {
    std::vector<std::string> out;
    for (const std::string& n : names) out.push_back(n + suffix);
    return out;
}

std::vector<std::string> timingColumns(const std::vector<std::string>& stages) {
    std::vector<std::string> columns = {"frame", "t"};
    for (const std::string& c : withSuffix(stages, "_ms")) columns.push_back(c);
    return columns;
}

}  // namespace

CsvTable::CsvTable(std::vector<std::string> numericColumns, std::vector<std::string> textColumns)
    : numeric_(numericColumns.size()), texts_(textColumns.size()) {
    CV_CheckGT(numeric_ + texts_, (size_t)0, "CsvTable: at least one column");
    std::vector<std::string> all = numericColumns;
    all.insert(all.end(), textColumns.begin(), textColumns.end());
    for (size_t i = 0; i < all.size(); ++i) header_ += (i ? "," : "") + csvField(all[i]);
    header_ += "\n";
}

void CsvTable::addRow(const std::vector<double>& numbers, const std::vector<std::string>& texts) {
    if (numbers.size() != numeric_ || texts.size() != texts_)
        CV_Error_(cv::Error::StsBadArg,
                  ("CsvTable::addRow: %zu numbers and %zu texts for a table of %zu and %zu columns", numbers.size(),
                   texts.size(), numeric_, texts_));
    char buf[32];
    bool first = true;
    for (double v : numbers) {
        std::snprintf(buf, sizeof buf, "%.9g", v);
        body_ << (first ? "" : ",") << (std::isfinite(v) ? buf : "nan");
        first = false;
    }
    for (const std::string& s : texts) {
        body_ << (first ? "" : ",") << csvField(s);
        first = false;
    }
    body_ << "\n";
    ++rows_;
}

std::string CsvTable::text() const { return header_ + body_.str(); }

void CsvTable::save(const OutputFolder& out, const std::string& name) const { out.writeText(name, text()); }

OdometryCsv::OdometryCsv()
    : table_({"t", "px", "py", "pz", "qx", "qy", "qz", "qw", "vx", "vy", "vz", "sigma_px", "sigma_py", "sigma_pz",
              "valid"},
             {"state"}) {}

void OdometryCsv::add(const cv::omnieval::StampedPose& p, const cv::Vec3d& v, const cv::Vec3d& s, bool valid,
                      const std::string& state) {
    const cv::Quatd& q = p.orientation;
    table_.addRow({p.t, p.position[0], p.position[1], p.position[2], q.x, q.y, q.z, q.w, v[0], v[1], v[2], s[0], s[1],
                   s[2], valid ? 1.0 : 0.0},
                  {state});
}

TimingCsv::TimingCsv(const std::vector<std::string>& stages) : table_(timingColumns(stages), {"note"}) {}

void TimingCsv::add(long frame, double t, const std::vector<double>& stageMs, const std::string& note) {
    std::vector<double> row = {(double)frame, t};
    row.insert(row.end(), stageMs.begin(), stageMs.end());
    table_.addRow(row, {note});
}

}  // namespace apps
}  // namespace rv
