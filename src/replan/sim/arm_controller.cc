#include "replan/sim/arm_controller.h"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <cmath>

#include "replan/common/error.h"
#include "replan/sim/frames.h"

namespace replan {
namespace {

// Columns of a row-major 3x3 rotation matrix.
void Axes(const mjtNum* mat, mjtNum x[3], mjtNum y[3], mjtNum z[3]) {
  for (int i = 0; i < 3; ++i) {
    x[i] = mat[3 * i];
    y[i] = mat[3 * i + 1];
    z[i] = mat[3 * i + 2];
  }
}

void ClipNorm(mjtNum* v, int n, mjtNum max_norm) {
  mjtNum norm = mju_norm(v, n);
  if (norm > max_norm) mju_scl(v, v, max_norm / norm, n);
}

// Rotates v about the unit axis a by angle_rad (right hand).
void RotateAbout(mjtNum v[3], const mjtNum a[3], double angle_rad) {
  mjtNum axv[3], out[3];
  mju_cross(axv, a, v);
  const double c = std::cos(angle_rad), sn = std::sin(angle_rad), along = mju_dot3(a, v) * (1 - c);
  for (int i = 0; i < 3; ++i) out[i] = v[i] * c + axv[i] * sn + a[i] * along;
  mju_copy3(v, out);
}

// The signed angle about the unit axis a from u to v, both projected on the plane normal to a.
double AngleAbout(const mjtNum a[3], const mjtNum u[3], const mjtNum v[3]) {
  mjtNum up[3], vp[3], c[3];
  mju_addScl3(up, u, a, -mju_dot3(u, a));
  mju_addScl3(vp, v, a, -mju_dot3(v, a));
  mju_cross(c, up, vp);
  return std::atan2(mju_dot3(c, a), mju_dot3(up, vp));
}

// The rotation angle from frame (x, y, z) to frame (xd, yd, zd), either way round z (the gripper
// is symmetric under a half turn about its approach axis): from the trace of the relative
// rotation, with the x and y terms taken with the sign that gives the nearer of the two.
double TurnBetween(const mjtNum x[3], const mjtNum y[3], const mjtNum z[3], const mjtNum xd[3],
                   const mjtNum yd[3], const mjtNum zd[3]) {
  const double square = std::abs(mju_dot3(x, xd) + mju_dot3(y, yd));
  return std::acos(std::clamp((square + mju_dot3(z, zd) - 1) / 2, -1.0, 1.0));
}

// The palm's frame held from the side: the approach axis (z) along the horizontal direction
// yaw, tilted down by pitch; the fingers (y) closing horizontally across it.
void SideFrame(double yaw, double pitch, mjtNum x[3], mjtNum y[3], mjtNum z[3]) {
  const double c = std::cos(yaw), sn = std::sin(yaw);
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  z[0] = cp * c, z[1] = cp * sn, z[2] = -sp;
  y[0] = -sn, y[1] = c, y[2] = 0;
  mju_cross(x, y, z);
}

// How much further a box with these horizontal half sizes reaches along the palm's y axis (the
// fingers' closing axis; `palm` and `body` are rotation matrices) than it would squared to the
// fingers on its nearer face pair.
double TurnedExcess(const mjtNum* palm, const mjtNum* body, const std::array<double, 2>& half) {
  const double ux = palm[1], uy = palm[4];
  const double norm = std::hypot(ux, uy);
  if (norm < 1e-9) return 0;
  const double cx = std::abs(ux * body[0] + uy * body[3]) / norm;  // along the body's x
  const double cy = std::abs(ux * body[1] + uy * body[4]) / norm;  // along its y
  const double reach = half[0] * cx + half[1] * cy;
  return std::max(0.0, reach - (cx >= cy ? half[0] : half[1]));
}

}  // namespace

// Of the two frames a half turn apart about the approach axis, the nearer one, unless turning the
// wrist (the last joint, whose axis is the approach axis) to it would take the wrist past its
// range and the other one is in range: then the other one, approached at most a quarter turn at
// a time (the cross-product error fades towards a half turn). Always turned to the nearer frame, a
// wrist near the end of its range cannot finish the turn, and the hand comes down on a box off
// square, lands on an edge and tips it.
void ArmController::ChooseHalfTurn(const mjData* d, const mjtNum x[3], mjtNum xd[3],
                                   mjtNum yd[3]) const {
  const int wrist = kArmDof - 1;
  const mjtNum* axis = d->xaxis + 3 * robot_.joint_id[wrist];
  double turn = AngleAbout(axis, x, xd);  // wrist turn to (xd, yd), in (-pi, pi]
  if (std::abs(turn) > M_PI / 2) {        // the other frame is nearer
    mju_scl3(xd, xd, -1);
    mju_scl3(yd, yd, -1);
    turn -= std::copysign(M_PI, turn);
  }
  const double q = d->qpos[robot_.qpos_adr[wrist]];
  const auto in_range = [&](double t, double margin) {
    return q + t >= robot_.q_min[wrist] + margin && q + t <= robot_.q_max[wrist] - margin;
  };
  const double other = turn - std::copysign(M_PI, turn);
  // The other frame must clear the limit by more: the wrist angle a frame needs drifts as the
  // arm moves.
  if (in_range(turn, settings_.joint_limit_margin_rad) ||
      !in_range(other, settings_.wrist_turn_margin_rad)) {
    return;
  }
  mju_scl3(xd, xd, -1);
  mju_scl3(yd, yd, -1);
  if (std::abs(other) > M_PI / 2) {
    const double back = other - std::copysign(M_PI / 2, other);  // leaves a quarter turn to go
    RotateAbout(xd, axis, -back);
    RotateAbout(yd, axis, -back);
  }
}

ArmControllerWorkspace::ArmControllerWorkspace(const mjModel* m)
    : jacp(3 * m->nv), jacr(3 * m->nv) {}

ArmController::ArmController(const mjModel*, const Robot& robot, ArmControllerSettings settings)
    : robot_(robot), settings_(settings) {}

std::unique_ptr<Servo> ArmController::Clone() const {
  auto copy = std::make_unique<ArmController>(*this);
  copy->workspaces_.clear();
  return copy;
}

void ArmController::Reserve(const mjModel* m, int workers) {
  workspaces_.clear();
  for (int w = 0; w < workers; ++w) workspaces_.emplace_back(m);
}

void ArmController::Apply(const mjModel* m, mjData* d, const Action& action, int worker) {
  Compute(m, d, action, workspaces_[worker]);
}

const Action& ArmController::ActionLower() {
  static const Action lower = {0.05, -0.75, 0.0, -M_PI, 0.0};
  return lower;
}

const Action& ArmController::ActionUpper() {
  static const Action upper = {0.95, 0.75, 1.0, M_PI, 1.0};
  return upper;
}

Action ArmController::CurrentAction(const mjData* d) const {
  const mjtNum* p = d->site_xpos + 3 * robot_.palm_site;
  const mjtNum* mat = d->site_xmat + 9 * robot_.palm_site;
  const double yaw = FloorYaw(mat);
  double opening = 0;
  for (int f = 0; f < 2; ++f) opening += d->qpos[robot_.finger_qpos_adr[f]];
  opening = std::clamp(opening / (2 * robot_.finger_open_m), 0.0, 1.0);
  return {p[0], p[1], p[2], yaw, opening};
}

double ArmController::TopDownYaw(const mjData* d, double action_yaw_rad) const {
  if (grasp_.has_fixed_yaw) return grasp_.fixed_yaw_rad;
  if (grasp_.align_body < 0) return action_yaw_rad;
  // The body's face direction nearest to the preferred yaw, or to the palm's current one.
  const double face = FloorYaw(d->xmat + 9 * grasp_.align_body) + grasp_.yaw_offset_rad;
  const double ref = grasp_.has_preferred_yaw ? grasp_.preferred_yaw_rad
                                              : FloorYaw(d->site_xmat + 9 * robot_.palm_site);
  return face + grasp_.yaw_period_rad * std::round((ref - face) / grasp_.yaw_period_rad);
}

void ArmController::SetGrasp(const HandMode& grasp) {
  if (!grasp.joint_target.empty() && grasp.joint_target.size() != kArmDof) {
    throw InputError(fmt::format("arm controller: a joint target needs {} positions, got {}",
                                 kArmDof, grasp.joint_target.size()));
  }
  grasp_ = grasp;
}

void ArmController::SolvePosture(const mjModel* m, mjData* d, const Action& target) {
  ArmControllerWorkspace ws(m);
  for (int j = 0; j < kArmDof; ++j) d->qpos[robot_.qpos_adr[j]] = robot_.home[j];
  constexpr double kDt = 0.02;  // s per iteration of the joint velocities
  for (int it = 0; it < 1000; ++it) {
    // The posture term pulls against the damped solve and leaves millimetres: off at the end.
    if (it == 700) settings_.posture_gain = 0;
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mjtNum qd[kArmDof];
    PalmVelocity(m, d, target, ws, qd);
    for (int j = 0; j < kArmDof; ++j) {
      mjtNum& q = d->qpos[robot_.qpos_adr[j]];
      q = std::clamp(q + kDt * qd[j], robot_.q_min[j] + settings_.joint_limit_margin_rad,
                     robot_.q_max[j] - settings_.joint_limit_margin_rad);
    }
  }
  mj_kinematics(m, d);
}

std::vector<double> ArmController::PostureAt(const mjModel* m,
                                             const std::array<double, 3>& position,
                                             double yaw_rad) const {
  return TopDownPostureAt(m, position, yaw_rad).joints;
}

FrameReach ArmController::ReachUnder(const mjModel* m, const mjData* state,
                                     const HandMode& grasp, const std::array<double, 3>& position,
                                     double yaw_rad,
                                     const std::function<double(const mjData*)>& turn_of) const {
  ArmController solver(m, robot_, settings_);
  solver.grasp_ = grasp;
  mjData* d = state != nullptr ? mj_copyData(nullptr, m, state) : mj_makeData(m);
  solver.SolvePosture(m, d, {position[0], position[1], position[2], yaw_rad, 1});
  FrameReach reach;
  reach.position_error_m = mju_dist3(d->site_xpos + 3 * robot_.palm_site, position.data());
  reach.turn_error_rad = turn_of(d);
  reach.reached = reach.position_error_m < 0.005 && reach.turn_error_rad < 0.05;
  if (reach.reached) {
    for (int j = 0; j < kArmDof; ++j) reach.joints.push_back(d->qpos[robot_.qpos_adr[j]]);
  }
  mj_deleteData(d);
  return reach;
}

FrameReach ArmController::TopDownPostureAt(const mjModel* m,
                                           const std::array<double, 3>& position,
                                           double yaw_rad) const {
  HandMode top_down;
  top_down.has_fixed_yaw = true;
  top_down.fixed_yaw_rad = yaw_rad;
  return ReachUnder(m, nullptr, top_down, position, yaw_rad, [&](const mjData* d) {
    const mjtNum* mat = d->site_xmat + 9 * robot_.palm_site;
    const double down = -mat[8];  // the palm's z axis (third column) against world -z
    const double turn = std::remainder(FloorYaw(mat) - yaw_rad, M_PI);
    return std::max(std::acos(std::min(1.0, down)), std::abs(turn));
  });
}

FrameReach ArmController::FramePostureAt(const mjModel* m, const mjData* state,
                                         int site) const {
  HandMode frame;
  frame.frame_site = site;
  mjData* d = mj_copyData(nullptr, m, state);
  mj_kinematics(m, d);
  const mjtNum* s = d->site_xpos + 3 * site;
  const std::array<double, 3> position = {s[0], s[1], s[2]};
  const FrameReach reach = ReachUnder(m, d, frame, position, 0, [&](const mjData* e) {
    mjtNum x[3], y[3], z[3], xs[3], ys[3], zs[3];
    Axes(e->site_xmat + 9 * robot_.palm_site, x, y, z);
    Axes(e->site_xmat + 9 * site, xs, ys, zs);
    return TurnBetween(x, y, z, xs, ys, zs);
  });
  mj_deleteData(d);
  return reach;
}

FrameReach ArmController::SidePostureAt(const mjModel* m, const mjData* state,
                                        const std::array<double, 3>& position, double yaw_rad,
                                        double pitch_rad) const {
  HandMode side;
  side.has_side_approach = true;
  side.side_yaw_rad = yaw_rad;
  side.side_pitch_rad = pitch_rad;
  mjtNum xd[3], yd[3], zd[3];
  SideFrame(yaw_rad, pitch_rad, xd, yd, zd);
  return ReachUnder(m, state, side, position, 0, [&](const mjData* d) {
    mjtNum x[3], y[3], z[3];
    Axes(d->site_xmat + 9 * robot_.palm_site, x, y, z);
    return TurnBetween(x, y, z, xd, yd, zd);
  });
}

void ArmController::PalmVelocity(const mjModel* m, mjData* d, const Action& action,
                                 ArmControllerWorkspace& ws, mjtNum qd[kArmDof]) const {
  const ArmControllerSettings& s = settings_;
  const int palm = robot_.palm_site;

  // The orientation to take: the grasp frame's, or top-down at a yaw; of the two equivalent
  // frames (the gripper is symmetric under a half turn about its approach axis), one.
  mjtNum x[3], y[3], z[3], xd[3], yd[3], zd[3];
  Axes(d->site_xmat + 9 * palm, x, y, z);
  if (grasp_.frame_site >= 0) {
    Axes(d->site_xmat + 9 * grasp_.frame_site, xd, yd, zd);
  } else if (grasp_.has_side_approach) {
    SideFrame(grasp_.side_yaw_rad, grasp_.side_pitch_rad, xd, yd, zd);
  } else {
    const double yaw = TopDownYaw(d, action[3]);
    const double c = std::cos(yaw), sn = std::sin(yaw);
    xd[0] = c, xd[1] = sn, xd[2] = 0;
    yd[0] = sn, yd[1] = -c, yd[2] = 0;
    zd[0] = 0, zd[1] = 0, zd[2] = -1;
  }
  // How far the hand is turned from that orientation, either way round its approach axis (before
  // ChooseHalfTurn, which may aim at a frame part of the way there).
  const bool standoff = grasp_.frame_site >= 0 && grasp_.frame_standoff_m > 0;
  double turn = 0;
  if (standoff) {
    turn = TurnBetween(x, y, z, xd, yd, zd);
  }
  ChooseHalfTurn(d, x, xd, yd);

  // Position error -> linear velocity.
  const mjtNum* p = d->site_xpos + 3 * palm;
  mjtNum target[3] = {action[0], action[1], action[2]};
  const mjtNum* b = grasp_.descend_body >= 0 ? d->xpos + 3 * grasp_.descend_body : nullptr;
  // How far the open palm's target stays from the body (above it, or behind it for a hand held
  // from the side) when the palm is `excess` off beyond the allowance: the reach height, or the
  // funnel below it.
  auto DescendFloor = [&](double excess) {
    return grasp_.descend_slope > 0
               ? std::min(grasp_.descend_height_m,
                          grasp_.descend_above_m + grasp_.descend_slope * excess)
               : grasp_.descend_height_m;
  };
  if (b != nullptr && grasp_.has_side_approach) {
    // The same floor along the approach axis: the palm's depth behind the body's origin, and
    // its offsets off the approach line through it along the palm's x and y.
    const mjtNum rel[3] = {p[0] - b[0], p[1] - b[1], p[2] - b[2]};
    const double behind = -mju_dot3(rel, zd);
    if (behind > grasp_.descend_above_m) {
      const double excess = std::max(std::abs(mju_dot3(rel, x)) - grasp_.descend_within_x_m,
                                     std::abs(mju_dot3(rel, y)) - grasp_.descend_within_y_m);
      if (excess > 0) {
        const double floor = DescendFloor(excess);
        const double target_behind = (b[0] - target[0]) * zd[0] + (b[1] - target[1]) * zd[1] +
                                     (b[2] - target[2]) * zd[2];
        if (target_behind < floor) mju_addToScl3(target, zd, target_behind - floor);
      }
    }
  } else if (b != nullptr && p[2] > b[2] + grasp_.descend_above_m) {
    const mjtNum* rot = d->site_xmat + 9 * palm;
    const AxesOffset off = HorizontalOffsetAlongAxes(rot, p[0] - b[0], p[1] - b[1]);
    const double turned =
        TurnedExcess(rot, d->xmat + 9 * grasp_.descend_body, grasp_.descend_half_m);
    const double excess =
        std::max(off.x - grasp_.descend_within_x_m, off.y + turned - grasp_.descend_within_y_m);
    if (excess > 0) {
      target[2] = std::max(target[2], b[2] + DescendFloor(excess));
    }
  }
  if (standoff) {
    // Turned from the frame by more than the first angle, the target stays behind the site's
    // approach plane, by all of the stand-off from the second angle on.
    const auto& fade = grasp_.frame_standoff_turn_rad;
    const double back =
        grasp_.frame_standoff_m * std::clamp((turn - fade[0]) / (fade[1] - fade[0]), 0.0, 1.0);
    const mjtNum* site = d->site_xpos + 3 * grasp_.frame_site;
    const double ahead = (target[0] - site[0]) * zd[0] + (target[1] - site[1]) * zd[1] +
                         (target[2] - site[2]) * zd[2] + back;
    if (ahead > 0) mju_addToScl3(target, zd, -ahead);
  }
  mjtNum twist[6];
  for (int i = 0; i < 3; ++i) twist[i] = target[i] - p[i];
  ClipNorm(twist, 3, s.position_error_clip_m);
  mju_scl3(twist, twist, s.position_gain);
  ClipNorm(twist, 3, s.max_linear_speed_m_s);

  // Orientation error from axis cross products.
  mjtNum err[3] = {0, 0, 0}, cross[3];
  mju_cross(cross, x, xd), mju_addTo3(err, cross);
  mju_cross(cross, y, yd), mju_addTo3(err, cross);
  mju_cross(cross, z, zd), mju_addTo3(err, cross);
  mju_scl3(twist + 3, err, 0.5 * s.orientation_gain);
  ClipNorm(twist + 3, 3, s.max_angular_speed_rad_s);

  // Palm Jacobian restricted to the arm joints: J is 6 x 7.
  mj_jacSite(m, d, ws.jacp.data(), ws.jacr.data(), palm);
  mjtNum jac[6 * kArmDof];
  for (int r = 0; r < 3; ++r) {
    for (int j = 0; j < kArmDof; ++j) {
      jac[r * kArmDof + j] = ws.jacp[r * m->nv + robot_.dof_adr[j]];
      jac[(r + 3) * kArmDof + j] = ws.jacr[r * m->nv + robot_.dof_adr[j]];
    }
  }

  // Damped least squares: qd = J^T (J J^T + lambda^2 I)^-1 twist.
  mjtNum a[36];
  mju_mulMatMatT(a, jac, jac, 6, kArmDof, 6);
  for (int i = 0; i < 6; ++i) a[7 * i] += s.damping * s.damping;
  mju_cholFactor(a, 6, 1e-9);
  mjtNum tmp6[6];
  mju_cholSolve(tmp6, a, twist, 6);
  mju_mulMatTVec(qd, jac, tmp6, 6, kArmDof);

  // Null-space posture term: (I - J+ J) k (home - q).
  mjtNum posture[kArmDof], jz[6], back[kArmDof];
  for (int j = 0; j < kArmDof; ++j) {
    posture[j] = s.posture_gain * (robot_.home[j] - d->qpos[robot_.qpos_adr[j]]);
  }
  mju_mulMatVec(jz, jac, posture, 6, kArmDof);
  mju_cholSolve(tmp6, a, jz, 6);
  mju_mulMatTVec(back, jac, tmp6, 6, kArmDof);
  for (int j = 0; j < kArmDof; ++j) qd[j] += posture[j] - back[j];
}

void ArmController::Compute(const mjModel* m, mjData* d, const Action& action,
                            ArmControllerWorkspace& ws) const {
  const ArmControllerSettings& s = settings_;
  mjtNum qd[kArmDof];
  if (!grasp_.joint_target.empty()) {
    for (int j = 0; j < kArmDof; ++j) {
      qd[j] = s.joint_target_gain * (grasp_.joint_target[j] - d->qpos[robot_.qpos_adr[j]]);
    }
  } else {
    PalmVelocity(m, d, action, ws, qd);
  }

  // Stay off the joint limits, then scale uniformly under the speed limits.
  double scale = 1.0;
  for (int j = 0; j < kArmDof; ++j) {
    const double q = d->qpos[robot_.qpos_adr[j]];
    if ((q < robot_.q_min[j] + s.joint_limit_margin_rad && qd[j] < 0) ||
        (q > robot_.q_max[j] - s.joint_limit_margin_rad && qd[j] > 0)) {
      qd[j] = 0;
    }
    scale = std::max(scale, std::abs(qd[j]) / (s.speed_fraction * robot_.speed_max[j]));
  }

  // Velocity servo with gravity and Coriolis compensation, within the torque limits.
  for (int j = 0; j < kArmDof; ++j) {
    const int dof = robot_.dof_adr[j];
    double tau = d->qfrc_bias[dof] + s.velocity_gain[j] * (qd[j] / scale - d->qvel[dof]);
    d->ctrl[robot_.actuator_id[j]] = std::clamp(tau, -robot_.torque_max[j], robot_.torque_max[j]);
  }
  const double opening = grasp_.gripper >= 0 ? grasp_.gripper : action[4];
  d->ctrl[robot_.gripper_actuator] =
      opening <= 0 ? robot_.grip_setpoint_m : std::min(opening, 1.0) * robot_.finger_open_m;
}

}  // namespace replan
