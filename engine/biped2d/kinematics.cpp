#include "biped2d/kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace walklab::biped2d {
namespace {

// A segment hanging down at absolute angle θ: direction (sin θ, -cos θ).
Vec2 downward(double sin_angle, double cos_angle) { return {sin_angle, -cos_angle}; }

// A foot-frame vector turned by the foot angle.
Vec2 rotate(const Vec2& local, double sin_angle, double cos_angle) {
  return {local.x() * cos_angle - local.y() * sin_angle,
          local.x() * sin_angle + local.y() * cos_angle};
}

}  // namespace

Kinematics compute_kinematics(const Params& params, const Vec9& q) {
  Kinematics k;
  k.hip = {q[kHipX], q[kHipY]};
  const double sb = std::sin(q[kBodyAngle]), cb = std::cos(q[kBodyAngle]);
  k.body_com = params.body.com_distance * Vec2(-sb, cb);
  const Vec2 foot_heel = params.foot.heel(), foot_toe = params.foot.toe(), foot_com = params.foot.com();
  for (int leg = 0; leg < 2; ++leg) {
    LegKinematics& l = k.legs[leg];
    const double st = std::sin(q[thigh_coordinate(leg)]), ct = std::cos(q[thigh_coordinate(leg)]);
    const double ss = std::sin(q[shank_coordinate(leg)]), cs = std::cos(q[shank_coordinate(leg)]);
    const double sf = std::sin(q[foot_coordinate(leg)]), cf = std::cos(q[foot_coordinate(leg)]);
    const Vec2 thigh_dir = downward(st, ct), shank_dir = downward(ss, cs);
    l.thigh = params.thigh.length * thigh_dir;
    l.thigh_com = params.thigh.com_distance * thigh_dir;
    l.shank = params.shank.length * shank_dir;
    l.shank_com = params.shank.com_distance * shank_dir;
    l.foot_com = rotate(foot_com, sf, cf);
    l.heel = rotate(foot_heel, sf, cf);
    l.toe = rotate(foot_toe, sf, cf);
  }
  return k;
}

Vec2 Kinematics::contact_point_velocity(int point, const Vec9& qd) const {
  const int leg = contact_leg(point);
  const LegKinematics& l = legs[leg];
  return Vec2(qd[kHipX], qd[kHipY]) + perp(l.thigh) * qd[thigh_coordinate(leg)] +
         perp(l.shank) * qd[shank_coordinate(leg)] +
         perp(l.contact_point(point % 2)) * qd[foot_coordinate(leg)];
}

void Kinematics::add_contact_point_force(int point, const Vec2& force, Vec9& generalised) const {
  const int leg = contact_leg(point);
  const LegKinematics& l = legs[leg];
  generalised[kHipX] += force.x();
  generalised[kHipY] += force.y();
  generalised[thigh_coordinate(leg)] += cross(l.thigh, force);
  generalised[shank_coordinate(leg)] += cross(l.shank, force);
  generalised[foot_coordinate(leg)] += cross(l.contact_point(point % 2), force);
}

Vec21 segment_com_coordinates(const Params& params, const Vec9& q) {
  const Kinematics k = compute_kinematics(params, q);
  Vec21 x;
  auto put = [&x](int segment, const Vec2& p, double angle) {
    x.segment<3>(3 * segment) << p.x(), p.y(), angle;
  };
  put(0, k.hip + k.body_com, q[kBodyAngle]);
  for (int leg = 0; leg < 2; ++leg) {
    const LegKinematics& l = k.legs[leg];
    put(1 + 3 * leg, k.hip + l.thigh_com, q[thigh_coordinate(leg)]);
    put(2 + 3 * leg, k.knee(leg) + l.shank_com, q[shank_coordinate(leg)]);
    put(3 + 3 * leg, k.ankle(leg) + l.foot_com, q[foot_coordinate(leg)]);
  }
  return x;
}

Vec2 centre_of_mass(const Params& params, const Kinematics& kin) {
  Vec2 weighted = params.body.mass * (kin.hip + kin.body_com);
  for (int leg = 0; leg < 2; ++leg) {
    const LegKinematics& l = kin.legs[leg];
    weighted += params.thigh.mass * (kin.hip + l.thigh_com) + params.shank.mass * (kin.knee(leg) + l.shank_com) +
                params.foot.mass * (kin.ankle(leg) + l.foot_com);
  }
  return weighted / params.total_mass();
}

Vec2 centre_of_mass_velocity(const Params& params, const Kinematics& kin, const Vec9& qd) {
  const Vec2 hip_rate(qd[kHipX], qd[kHipY]);
  Vec2 momentum = params.body.mass * (hip_rate + perp(kin.body_com) * qd[kBodyAngle]);
  for (int leg = 0; leg < 2; ++leg) {
    const LegKinematics& l = kin.legs[leg];
    const double thigh = qd[thigh_coordinate(leg)], shank = qd[shank_coordinate(leg)], foot = qd[foot_coordinate(leg)];
    const Vec2 knee_rate = hip_rate + perp(l.thigh) * thigh;
    const Vec2 ankle_rate = knee_rate + perp(l.shank) * shank;
    momentum += params.thigh.mass * (hip_rate + perp(l.thigh_com) * thigh) +
                params.shank.mass * (knee_rate + perp(l.shank_com) * shank) +
                params.foot.mass * (ankle_rate + perp(l.foot_com) * foot);
  }
  return momentum / params.total_mass();
}

StrikeGeometry strike_geometry(const Params& params, const Kinematics& kin, const State& state, int leg) {
  const int heel = 2 * leg, toe = heel + 1;  // ContactPointId
  const int touched = state.contacts[heel].touching || !state.contacts[toe].touching ? heel : toe;
  const Vec2 leg_line = (centre_of_mass(params, kin) - kin.contact_point(touched)).normalized();
  StrikeGeometry g;
  g.com_velocity = centre_of_mass_velocity(params, kin, state.qd);
  g.approach = g.com_velocity.dot(leg_line);
  const double speed = g.com_velocity.norm();
  g.collision_angle = speed > 0.0 ? std::asin(std::clamp(-g.approach / speed, -1.0, 1.0)) : 0.0;
  return g;
}

}  // namespace walklab::biped2d
