// A cargo transfer between two box ships (src/stability/transfer.*, issue 13 "Done when" 6):
// the total mass is conserved to round-off along the schedule, and the receiver's draft
// change per tonne matches its TPC at the current draft (ρ A_W / 100 t per cm) within 1 %;
// the donor rises by the same rule; a schedule that asks for more cargo than the donor holds
// is refused.
#include <gtest/gtest.h>

#include <cmath>

#include "stability/transfer.hpp"

namespace st = abreast::stability;
using st::Vec3;

namespace {

constexpr double kRho = 1025.0, kLng = 470.0;

st::Tank tank(const std::string& name, double l, double b, double h, const Vec3& c, double fill) {
  abreast::mesh::Mesh m = st::make_closed_box(l, b, h, 2, 2, 2);
  std::vector<abreast::mesh::Vec3> v = m.vertices();
  for (auto& p : v) p += c;
  return st::Tank{name, st::ClosedHull(abreast::mesh::Mesh(v, m.faces()), name), kLng, fill};
}

TEST(StabilityTransfer, MassIsConservedAndDraftsFollowTPC) {
  const st::ClosedHull flng(st::make_closed_box(120.0, 30.0, 20.0), "flng");
  const st::ClosedHull lngc(st::make_closed_box(100.0, 20.0, 15.0), "lngc");
  st::Ship donor{"flng", &flng, {}}, receiver{"lngc", &lngc, {}};
  donor.condition.lightship_mass = 2.0e7;
  donor.condition.lightship_center = Vec3(0, 0, 8.0);
  donor.condition.tanks = {tank("d1", 20, 20, 10, Vec3(-20, 0, 2), 0.9), tank("d2", 20, 20, 10, Vec3(20, 0, 2), 0.9)};
  receiver.condition.lightship_mass = 1.0e7;
  receiver.condition.lightship_center = Vec3(0, 0, 6.0);
  receiver.condition.tanks = {tank("r1", 30, 14, 8, Vec3(-25, 0, 2), 0.05), tank("r2", 30, 14, 8, Vec3(25, 0, 2), 0.05)};
  st::TransferSchedule s;
  s.rate = 1200.0;
  s.density = kLng;
  s.donor_tanks = {0, 1};
  s.receiver_tanks = {1, 0};
  s.duration = 4.0;
  s.time_step = 0.5;
  s.criteria = false;
  const st::TransferResult r = st::run_transfer(donor, receiver, s, kRho);
  ASSERT_EQ(r.points.size(), 9u);
  const double total0 = r.points.front().donor.mass + r.points.front().receiver.mass;
  for (const auto& p : r.points) {
    EXPECT_NEAR(p.donor.mass + p.receiver.mass, total0, 1e-12 * total0) << "t = " << p.time;
    EXPECT_NEAR(p.receiver.mass - r.points.front().receiver.mass, kLng * p.transferred, 1e-9 * total0) << p.time;
  }
  for (std::size_t k = 1; k < r.points.size(); ++k) {
    const auto& a = r.points[k - 1].receiver;
    const auto& b = r.points[k].receiver;
    const double dm = b.mass - a.mass;                    // kg
    const double tpc = kRho * a.floating.immersed.waterplane_area / 100.0;  // kg per cm
    const double dT = b.floating.attitude.draft - a.floating.attitude.draft;  // m (trim is small)
    EXPECT_NEAR(100.0 * dT, dm / tpc, 0.01 * dm / tpc) << "step " << k;
    const auto& da = r.points[k - 1].donor;
    const auto& db = r.points[k].donor;
    const double tpc_d = kRho * da.floating.immersed.waterplane_area / 100.0;
    EXPECT_NEAR(100.0 * (db.floating.attitude.draft - da.floating.attitude.draft), (db.mass - da.mass) / tpc_d,
                0.01 * std::abs((db.mass - da.mass) / tpc_d));
  }
  EXPECT_GT(r.points.back().receiver.floating.attitude.draft, r.points.front().receiver.floating.attitude.draft);
  s.duration = 40.0;  // 48,000 m³: more than the donor's 7,200 m³
  EXPECT_THROW(st::run_transfer(donor, receiver, s, kRho), std::invalid_argument);
}

}  // namespace
