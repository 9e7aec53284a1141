// The multibody side of body.fmu: Simbody builds and integrates the planar 7-segment tree;
// every force (muscles, contact, harness, joint limits) comes from the Rust force model through
// one callback per force evaluation (see src/body_system.cpp).
#pragma once

#include <cstdint>
#include <memory>

#include "rust/cxx.h"

namespace gait {

struct SystemSpec;
struct ForceModel;
class BodySystemImpl;

class BodySystem {
public:
    BodySystem(const SystemSpec& spec, rust::Box<ForceModel> forces);
    ~BodySystem();

    // Set the full state (time, 9 q, 9 u, nz muscle states) and realize it; the integrator
    // restarts from it with `step_hint` as its first step size.
    void set_state(double t, rust::Slice<const double> q, rust::Slice<const double> u, rust::Slice<const double> z,
                   double step_hint);
    // The step size the integrator would take next (part of the FMU state: with it a restored
    // state continues exactly as the uninterrupted run).
    double predicted_step() const;
    // Copy the current state out.
    void get_state(rust::Slice<double> q, rust::Slice<double> u, rust::Slice<double> z) const;
    double time() const;
    // Integrate to t_end with the excitations held; returns the integrator steps taken. Throws
    // with a reason if the integrator fails.
    int64_t advance(double t_end, rust::Slice<const double> excitation);
    // Kinetic + gravitational potential energy (J).
    double energy() const;
    // Force evaluations since construction.
    int64_t force_evaluations() const;
    // Simbody's mass matrix at the current state (row-major), to test the force model's.
    void simbody_mass_matrix(rust::Slice<double> m) const;

private:
    std::unique_ptr<BodySystemImpl> impl;
};

std::unique_ptr<BodySystem> new_body_system(const SystemSpec& spec, rust::Box<ForceModel> forces);

}  // namespace gait
