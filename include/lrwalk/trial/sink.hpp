// The kinematics output of a trial: the samples a trial hands to a sink every n-th step, and the
// 2D trial's CSV writer (docs/CONFIG.md, `lrwalk eval --kinematics`).
#pragma once

#include <array>
#include <iosfwd>
#include <string>

#include "lrwalk/control/roles.hpp"
#include "lrwalk/model2d/model.hpp"

namespace lrwalk::trial {

/// One step of a trial as seen by a KinematicsSink: the state at the start of the step and what
/// acted during it.
struct KinematicsSample {
  double t_s;
  const model2d::Vec9& q;
  const model2d::Vec9& qd;
  std::array<bool, model2d::kNumContactPoints> touching;  ///< heel_l, toe_l, heel_r, toe_r at t
  control::Roles roles;               ///< the roles the controller used (contacts of the last step)
  const model2d::Joint6& torque_Nm;   ///< actuator torques (Joint6 order)
  double torque_cost_Nms;             ///< C_tau spent before this step
  double hip_x_m;
};

/// Receives every every()-th step of a trial as a Sample (the trial calls record() from its own
/// thread). The 2D trial's samples are KinematicsSample, the 3D trial's trial3d::Kinematics3dSample.
template <class Sample>
class SampleSink {
 public:
  explicit SampleSink(int every = 1) : every_(every < 1 ? 1 : every) {}
  virtual ~SampleSink() = default;
  virtual void record(const Sample& sample) = 0;
  int every() const { return every_; }

 private:
  int every_;
};
using KinematicsSink = SampleSink<KinematicsSample>;

/// Writes the samples as CSV: t, q_*, qd_* (names as the simulate trajectory), heel_l, toe_l,
/// heel_r, toe_r (0/1), stance (0 left, 1 right), double_stance (0/1), tau_* (six joints),
/// torque_cost, hip_x. The header is written on construction.
class KinematicsCsvWriter : public KinematicsSink {
 public:
  explicit KinematicsCsvWriter(std::ostream& out, int every = 1);
  void record(const KinematicsSample& sample) override;
  static std::string header();

 private:
  std::ostream& out_;
};

}  // namespace lrwalk::trial
