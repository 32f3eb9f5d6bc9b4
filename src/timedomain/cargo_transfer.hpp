// A floating body whose mass properties follow a cargo-transfer schedule (issue 13,
// `loading: {..., follow_transfer: true}`; docs/theory_timedomain.md "Mass that follows a
// transfer"): an mbd::MassSchedule (mbd/mass_schedule.hpp) evaluating the ship's loading
// condition along stability::TransferSchedule.
//   transfer time τ(t) = min(τ₀ + t/3600, duration)  (h; τ₀ = the loading's time_h; past the
//   end of the schedule the condition stays at its end); volume moved q = rate · τ
//   (stability::move_cargo: the donor's tanks empty, the receiver's fill, in their order);
//   m, G, I_G, Σρ i_t, Σρ i_l = stability::mass_properties of that condition at the reference
//   attitude a₀ (the equilibrium at τ₀, where the database was computed: the liquids' shapes
//   are those at a₀; their shift as the ship turns is the free-surface term), then in the
//   body's axes (earth-aligned at a₀, origin the database COG = G(τ₀)):
//   c = R₀ (G(τ) − G(τ₀)), I = R₀ I_G(τ) R₀ᵀ, F = Σρ i(τ) − Σρ i(τ₀) (the database's C44/C55
//   hold the free surfaces at τ₀), R₀ = Ry(θ₀) Rx(φ₀).
// Mass is conserved between the two ships to round-off (each moves the same q; test).
// A function of t alone: checkpoints save nothing for it.
// Depends on: mbd (MassSchedule), stability (loading, transfer).
#pragma once

#include <string>
#include <vector>

#include "mbd/mass_schedule.hpp"
#include "stability/loading.hpp"
#include "stability/transfer.hpp"

namespace abreast::timedomain {

/// The ship a body follows and where its frame is.
struct TransferShip {
  stability::LoadingCondition start;   ///< the condition at transfer time 0
  bool receiver = false;               ///< fills (else the donor: empties)
  stability::Attitude attitude;        ///< a₀, the equilibrium at τ₀
  stability::Vec3 reference_center = stability::Vec3::Zero();  ///< G(τ₀), ship axes
  double reference_free_surface_x = 0.0, reference_free_surface_y = 0.0;  ///< Σρ i_t, Σρ i_l at τ₀, kg·m
};

class CargoTransferSchedule final : public mbd::MassSchedule {
 public:
  /// `start_h`: τ₀ (h, 0 ≤ τ₀ ≤ duration). @throws std::invalid_argument when the schedule
  /// cannot be served to its end (move_cargo) or the lightship has no radii of gyration.
  CargoTransferSchedule(std::string name, int model_body, TransferShip ship, stability::TransferSchedule schedule,
                        double start_h);
  void evaluate(double t, std::span<mbd::BodyMassProperties> out) const override;
  /// τ(t), h.
  double transfer_time(double t) const;
  /// The properties at transfer time τ (h), in the body's axes.
  mbd::BodyMassProperties at_transfer_time(double tau) const;
  double start_h() const { return start_h_; }
  const stability::TransferSchedule& schedule() const { return schedule_; }

 private:
  TransferShip ship_;
  stability::TransferSchedule schedule_;
  double start_h_ = 0.0;
};

}  // namespace abreast::timedomain
