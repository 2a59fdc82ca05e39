// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// The EKF's IMU noise and camera-to-IMU transform of a Multi-FoV sequence, shared by omnivo_run --imu and
// omnivo_vo_cpu --imu (bench/), so the timed fused run is configured exactly as the tool runs it.
#ifndef ROBOVISION_OMNIVIO_SEQUENCE_RIG_HPP
#define ROBOVISION_OMNIVIO_SEQUENCE_RIG_HPP

#include "opencv2/omnidata.hpp"
#include "opencv2/omnivio.hpp"
#include "robovision/cli.hpp"
#include <string>

namespace rv {
namespace omnitools {

/** Where setSequenceRig found the rig: false fields leave the OmniVoOptions defaults for the caller to report or
    replace (the noise stays at ImuEkfOptions' 'good' preset, the transform at identity). */
struct SequenceRig {
    bool noiseFound = false;      //!< a preset or a sensor.yaml gave the IMU noise
    bool transformFound = false;  //!< a sensor.yaml gave the camera-to-IMU transform
};

/** Sets v.ekf.noise from imuNoise (a preset name "ideal", "good", "cheap", or a EuRoC sensor.yaml; empty: the
    sequence's imu0/sensor.yaml) and v.ekf.R_BC / t_BC from cameraImu (a EuRoC sensor.yaml whose T_BS is the camera
    in the body frame; empty: the sequence's cam0/sensor.yaml), the camera expressed in the IMU frame through the
    IMU's own T_BS. Throws rv::cli::BadInput for a noise file of another sensor type (a bad file: readSensorYaml's
    cv::Exception). */
inline SequenceRig setSequenceRig(const std::string& imuNoise, const std::string& cameraImu,
                                  const cv::omnidata::OmniSequence& seq, cv::omnivio::OmniVoOptions& v) {
    SequenceRig found;
    const bool preset = imuNoise == "ideal" || imuNoise == "good" || imuNoise == "cheap";
    const std::string noiseFile = preset ? "" : (imuNoise.empty() ? seq.imuYaml : imuNoise);
    cv::Matx33d R_BI = cv::Matx33d::eye();  // IMU-to-body: identity unless the IMU's sensor.yaml says otherwise
    cv::Vec3d t_BI;
    if (preset) {
        v.ekf.noise = cv::omnidata::ImuNoise::preset(imuNoise);
        found.noiseFound = true;
    } else if (!noiseFile.empty()) {
        const cv::omnidata::SensorYaml imu = cv::omnidata::readSensorYaml(noiseFile);
        if (imu.sensorType != "imu")
            throw cli::BadInput{"--imu-noise: '" + noiseFile + "' has sensor_type " + imu.sensorType +
                                ", expected imu"};
        v.ekf.noise = imu.noise;
        R_BI = imu.R_BS;
        t_BI = imu.t_BS;
        found.noiseFound = true;
    }
    const std::string rigFile = cameraImu.empty() ? seq.cameraYaml : cameraImu;
    if (!rigFile.empty()) {
        const cv::omnidata::SensorYaml cam = cv::omnidata::readSensorYaml(rigFile);
        // The EKF wants the camera in the IMU frame: T_IC = T_BI^-1 T_BC.
        v.ekf.R_BC = R_BI.t() * cam.R_BS;
        v.ekf.t_BC = R_BI.t() * (cam.t_BS - t_BI);
        found.transformFound = true;
    }
    return found;
}

}  // namespace omnitools
}  // namespace rv

#endif
