// Simbody multibody system of body.fmu. Built with -UNDEBUG on purpose: Debian's Simbody 3.7
// headers change a struct's layout under NDEBUG and crash at the first State copy.
#include "body/include/body_system.h"
#include "body/src/bridge.rs.h"

#include <Simbody.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

using namespace SimTK;

namespace gait {

namespace {
constexpr int NQ = 9;

// Copy n numbers of a vector from `offset` on. Vector element access goes through an
// out-of-line, asserting helper for each element, which cost more than the copies it served;
// state vectors are contiguous, the element-wise path is only a fallback. Never throws.
void copyOut(const Vector& v, int offset, int n, double* out) {
    if (v.hasContiguousData()) {
        const double* p = v.getContiguousScalarData() + offset;
        std::copy(p, p + n, out);
    } else {
        for (int i = 0; i < n; ++i) out[i] = v[offset + i];
    }
}

// Copy n numbers into a vector from `offset` on (see copyOut).
void copyIn(const double* in, int n, Vector& v, int offset) {
    if (v.hasContiguousData()) {
        std::copy(in, in + n, v.updContiguousScalarData() + offset);
    } else {
        for (int i = 0; i < n; ++i) v[offset + i] = in[i];
    }
}
}

// All forces of the model, computed in Rust as generalized forces; the muscle states are Simbody
// z variables whose derivatives come from the same call.
class RustForces : public Force::Custom::Implementation {
public:
    RustForces(const ForceModel& model, const GeneralForceSubsystem& subsystem, int nz,
               const std::vector<double>& excitation, long& evaluations)
        : model(model), subsystem(subsystem), nz(nz), excitation(excitation), evaluations(evaluations) {}

    void realizeTopology(State& state) const override {
        zStart = state.allocateZ(subsystem.getMySubsystemIndex(), Vector(nz, 0.0));
    }

    void calcForce(const State& state, Vector_<SpatialVec>&, Vector_<Vec3>&, Vector& mobilityForces) const override {
        double gen[NQ];
        evaluate(state, gen);
        for (int i = 0; i < NQ; ++i) mobilityForces[i] += gen[i];
    }

    // The force model at `state` (realized to Velocity at least): its generalized forces into
    // `gen`, its state rates into `rates()`, its linearization when `linearize`.
    void evaluate(const State& state, double (&gen)[NQ]) const {
        double qa[NQ], ua[NQ];
        std::fill(gen, gen + NQ, 0.0);
        copyOut(state.getQ(), 0, NQ, qa);
        copyOut(state.getU(), 0, NQ, ua);
        z.resize(nz);
        copyOut(state.getZ(subsystem.getMySubsystemIndex()), int(zStart), nz, z.data());
        zdot.resize(nz);
        ++evaluations;
        damping.resize(linearize ? NQ * NQ : 0);
        rateSlope.resize(linearize ? nz : 0);
        rateSpeed.resize(linearize ? nz * NQ : 0);
        ratePosition.resize(linearize ? nz * NQ : 0);
        bool ok = model.compute(rust::Slice<const double>(qa, NQ), rust::Slice<const double>(ua, NQ),
                                rust::Slice<const double>(z.data(), z.size()),
                                rust::Slice<const double>(excitation.data(), excitation.size()),
                                rust::Slice<double>(gen, NQ), rust::Slice<double>(zdot.data(), zdot.size()),
                                rust::Slice<double>(damping.data(), damping.size()),
                                rust::Slice<double>(rateSlope.data(), rateSlope.size()),
                                rust::Slice<double>(rateSpeed.data(), rateSpeed.size()),
                                rust::Slice<double>(ratePosition.data(), ratePosition.size()));
        if (!ok) throw std::runtime_error("the force model produced a non-finite value");
    }

    // the state rates of the last evaluation
    const std::vector<double>& rates() const { return zdot; }

    void realizeAcceleration(const State& state) const override {
        // calcForce ran at Dynamics stage for this same state
        copyIn(zdot.data(), nz, state.updZDot(subsystem.getMySubsystemIndex()), int(zStart));
    }

    Real calcPotentialEnergy(const State&) const override { return 0; }

    int zOffset() const { return int(zStart); }

    // also ask for the force model's linearization (for the linearly implicit step)
    bool linearize = false;
    // ∂gen/∂u, ∂żᵢ/∂zᵢ, ∂ż/∂u and ∂ż/∂q (matrices row-major) of the last evaluation, when
    // `linearize`
    mutable std::vector<double> damping, rateSlope, rateSpeed, ratePosition;

private:
    const ForceModel& model;
    const GeneralForceSubsystem& subsystem;
    int nz;
    const std::vector<double>& excitation;
    long& evaluations;
    mutable ZIndex zStart;
    mutable std::vector<double> z, zdot;
};

// Solve a·x = b in place (b becomes x) for a symmetric positive definite 9×9 a by Cholesky
// factorization: M − h·D is one (M is, D is symmetric negative semidefinite). Written out because
// SimTK's FactorLU (LAPACK through Matrix_ element access) cost more than the solve itself.
void solveSymmetricPositiveDefinite(double (&a)[NQ][NQ], double (&b)[NQ]) {
    for (int j = 0; j < NQ; ++j) {
        double d = a[j][j];
        for (int k = 0; k < j; ++k) d -= a[j][k] * a[j][k];
        if (!(d > 0)) throw std::runtime_error("the step matrix M − h·D is not positive definite");
        a[j][j] = std::sqrt(d);
        for (int i = j + 1; i < NQ; ++i) {
            double x = a[i][j];
            for (int k = 0; k < j; ++k) x -= a[i][k] * a[j][k];
            a[i][j] = x / a[j][j];
        }
    }
    for (int i = 0; i < NQ; ++i) {  // L·y = b
        for (int k = 0; k < i; ++k) b[i] -= a[i][k] * b[k];
        b[i] /= a[i][i];
    }
    for (int i = NQ - 1; i >= 0; --i) {  // Lᵀ·x = y
        for (int k = i + 1; k < NQ; ++k) b[i] -= a[k][i] * b[k];
        b[i] /= a[i][i];
    }
}

class BodySystemImpl {
public:
    BodySystemImpl(const SystemSpec& spec, rust::Box<ForceModel> forcesIn)
        : forces(std::move(forcesIn)), nz(int(spec.nz)), excitation(spec.nmuscles, 0.0), matter(system), general(system) {
        if (spec.segments.size() != 7 * 4 || spec.joints.size() != 2 * 8)
            throw std::invalid_argument("body spec: 7 segments × (mass, com x, com y, izz) and 2 × 8 joint numbers expected");
        auto mass = [&](int k) {
            const double m = spec.segments[4 * k], cx = spec.segments[4 * k + 1], cy = spec.segments[4 * k + 2],
                         izz = spec.segments[4 * k + 3];
            const Vec3 com(cx, cy, 0);
            return MassProperties(m, com, Inertia(izz).shiftFromMassCenter(com, m));
        };
        gravity = Force::Gravity(general, matter, -YAxis, spec.gravity);
        MobilizedBody::Planar pelvis(matter.Ground(), Transform(), Body::Rigid(mass(0)), Transform());
        // knee flexion + is a rotation about −z: flip both pin frames by π about x
        const Rotation flip(Pi, XAxis);
        for (int s = 0; s < 2; ++s) {
            const double* j = &spec.joints[8 * s];  // hip xy, knee-in-femur xy, knee-in-tibia xy, ankle-in-tibia xy
            MobilizedBody::Pin thigh(pelvis, Transform(Vec3(j[0], j[1], 0)), Body::Rigid(mass(1 + 3 * s)), Transform());
            MobilizedBody::Pin shank(thigh, Transform(flip, Vec3(j[2], j[3], 0)), Body::Rigid(mass(2 + 3 * s)),
                                     Transform(flip, Vec3(j[4], j[5], 0)));
            MobilizedBody::Pin foot(shank, Transform(Vec3(j[6], j[7], 0)), Body::Rigid(mass(3 + 3 * s)), Transform());
        }
        custom = new RustForces(*forces, general, nz, excitation, evaluations);
        Force::Custom(general, custom);
        system.realizeTopology();
        state = system.getDefaultState();
        if (state.getNQ() != NQ || state.getNU() != NQ) throw std::logic_error("the body must have 9 coordinates");
        switch (spec.integrator) {
            case 0: integ.reset(new SemiExplicitEuler2Integrator(system)); break;
            case 1: integ.reset(new RungeKuttaMersonIntegrator(system)); break;
            case 2: integ.reset(new SemiExplicitEulerIntegrator(system, spec.fixed_step)); break;
            case 3: integ.reset(new RungeKutta3Integrator(system)); break;
            case 4: integ.reset(new VerletIntegrator(system)); break;
            case 5: integ.reset(new RungeKutta2Integrator(system)); break;
            case 6: case 7: break;
            default: throw std::invalid_argument("integrator " + std::to_string(spec.integrator) + " is not 0 to 7");
        }
        if (spec.integrator == 6 || spec.integrator == 7) {
            fixedStep = spec.fixed_step;
            custom->linearize = true;
            realizedLoop = spec.integrator == 7;
        } else if (spec.integrator != 2) {
            integ->setAccuracy(spec.accuracy);
            integ->setMaximumStepSize(spec.max_step);
            maxStep = spec.max_step;
        } else {
            fixedStep = spec.fixed_step;
        }
        if (integ) {
            integ->setAllowInterpolation(false);
            integ->setProjectEveryStep(false);
            integ->setReturnEveryInternalStep(false);
        }
        system.realize(state, Stage::Acceleration);
        // the planar joint and the pins have q̇ = u: the operator loop relies on it
        Vector probe(NQ), probeDot;
        for (int i = 0; i < NQ; ++i) probe[i] = 1.5 + i;
        matter.multiplyByN(state, false, probe, probeDot);
        for (int i = 0; i < NQ; ++i)
            if (probeDot[i] != probe[i]) throw std::logic_error("the body's mobilizers must have q̇ = u");
    }

    // what the force element refers to comes first, so it outlives the system
    rust::Box<ForceModel> forces;
    int nz;
    std::vector<double> excitation;
    long evaluations = 0;
    MultibodySystem system;
    SimbodyMatterSubsystem matter;
    GeneralForceSubsystem general;
    RustForces* custom = nullptr;  // owned by the force subsystem
    Force::Gravity gravity;
    // the linearly implicit loop through a full realization to accelerations each step (method
    // 7, the implementation before the operators, kept to compare against)
    bool realizedLoop = false;
    // the net generalized force f − c(q, u) at `state`, when `netFresh` (the operator loop)
    double net[NQ] = {0};
    bool netFresh = false;
    // storage the loop reuses from step to step
    Vector scratchU, scratchQdot, scratchApplied, scratchResidual, zeroUdot;
    Vector_<SpatialVec> scratchGravity;
    std::vector<double> scratchZ, scratchRate, scratchSlope;
    State state;  // the current state while `fresh`, else the integrator holds it
    bool fresh = true;
    double stepHint = 1e-4;
    double maxStep = 0;    // error-controlled methods
    double fixedStep = 0;  // > 0 for the fixed-step methods (2 and 6)
    std::unique_ptr<Integrator> integ;  // null for this FMU's own linearly implicit step (6)

    const State& current() const { return fresh ? state : integ->getState(); }

    // Linearly implicit Euler on Simbody's operators, without Simbody's integrator, one force
    // evaluation per step: (M − h·D)·Δu = h·M·u̇ with D the dissipative part of ∂f/∂u from the
    // force model (contact, friction, muscle and limit damping: the terms that make an explicit
    // 1 ms step unstable),
    // q += h·N(q)·u_new, and each state rate implicit in its own state and in the new speeds
    // and coordinates: Δz = h·(ż + ∂ż/∂u·Δu + ∂ż/∂q·Δq)/(1 − h·∂ż/∂z) (the bristles move with
    // the new speeds, as q; the fibers follow their MTU lengths).
    // Simbody's SemiExplicitEulerIntegrator needs 0.1 ms steps and spends more in its stepping
    // machinery than in the dynamics; this is the scheme of MuJoCo's "implicitfast".
    //
    // Per step Simbody realizes the tree's position and velocity kinematics only (not the
    // stages), the force model is called directly, q̇ = u (checked at construction), and
    // Simbody's inverse-dynamics operator gives the net generalized force
    // f − c(q, u) = −residual(u̇ = 0) with gravity as its body forces: the articulated-body
    // inertias and the forward dynamics of a realization to accelerations are never needed,
    // since M comes from the force model's kinematics. Method 7 keeps that realization
    // (h·M·u̇ on the right-hand side) to compare against; the two agree to rounding.
    int64_t leanAdvance(double t_end) {
        State& s = state;
        const SubsystemIndex sub = general.getMySubsystemIndex();
        const int zOff = custom->zOffset();
        const double t0 = s.getTime();
        const int n = std::max(1, int(std::ceil((t_end - t0) / fixedStep - 1e-9)));
        const double h = (t_end - t0) / n;
        // the loop's vectors live with the system: a step allocates nothing
        Vector& u = scratchU;
        Vector& qdot = scratchQdot;
        std::vector<double>& z0 = scratchZ;
        std::vector<double>& rate = scratchRate;
        std::vector<double>& slope = scratchSlope;
        u.resize(NQ);
        qdot.resize(NQ);
        z0.resize(nz);
        rate.resize(nz);
        slope.resize(nz);
        const int na = int(excitation.size());
        for (int k = 0; k < n; ++k) {
            // a step starts where the last one ended, evaluated there: the forces do not depend
            // on the excitations, only the activation rates do, and those are redone below
            if (realizedLoop) {
                system.realize(s, Stage::Acceleration);
                copyOut(s.getZDot(sub), zOff, nz, rate.data());
            } else {
                if (!netFresh) evaluateNet(s);
                std::copy(custom->rates().begin(), custom->rates().end(), rate.begin());
            }
            const std::vector<double>& D = custom->damping;
            copyOut(s.getZ(sub), zOff, nz, z0.data());
            std::copy(custom->rateSlope.begin(), custom->rateSlope.end(), slope.begin());
            forces->activation(rust::Slice<const double>(excitation.data(), na), rust::Slice<const double>(z0.data(), na),
                               rust::Slice<double>(rate.data(), na), rust::Slice<double>(slope.data(), na));
            // M from the force model's kinematics (tested against Simbody's calcM, which
            // costs more: one multiplyByM per column through Matrix_ element access)
            double m[NQ * NQ] = {0}, ud[NQ], q[NQ];  // a zero M fails the factorization below
            copyOut(s.getQ(), 0, NQ, q);
            forces->mass_matrix(rust::Slice<const double>(q, NQ), rust::Slice<double>(m, NQ * NQ));
            double a[NQ][NQ], b[NQ];
            if (realizedLoop) copyOut(s.getUDot(), 0, NQ, ud);
            for (int i = 0; i < NQ; ++i) {
                b[i] = realizedLoop ? 0 : h * net[i];
                for (int j = 0; j < NQ; ++j) {
                    a[i][j] = m[NQ * i + j] - h * D[NQ * i + j];
                    if (realizedLoop) b[i] += h * m[NQ * i + j] * ud[j];
                }
            }
            solveSymmetricPositiveDefinite(a, b);  // b is now Δu
            double un[NQ], dq[NQ];
            copyOut(s.getU(), 0, NQ, un);
            for (int i = 0; i < NQ; ++i) un[i] += b[i];
            if (realizedLoop) {
                copyIn(un, NQ, u, 0);
                matter.multiplyByN(s, false, u, qdot);
                copyOut(qdot, 0, NQ, dq);
            } else {
                // q̇ = N(q)·u with N = I (checked when the system is built); multiplyByN needs
                // the Position stage, which the operator loop no longer realizes
                std::copy(un, un + NQ, dq);
            }
            for (int i = 0; i < NQ; ++i) dq[i] *= h;
            const std::vector<double>& Ru = custom->rateSpeed;
            const std::vector<double>& Rq = custom->ratePosition;
            for (int i = 0; i < nz; ++i) {
                double r = rate[i];
                // an activation's rate depends on neither speeds nor coordinates (its rows are 0)
                if (i >= na)
                    for (int j = 0; j < NQ; ++j) r += Ru[NQ * i + j] * b[j] + Rq[NQ * i + j] * dq[j];
                const double sl = std::min(slope[i], 0.0);  // only relaxing modes are made implicit
                z0[i] += h * r / (1.0 - h * sl);
            }
            double qn[NQ];
            bool finite = true;
            for (int i = 0; i < NQ; ++i) {
                qn[i] = q[i] + dq[i];
                finite = finite && std::isfinite(qn[i]) && std::isfinite(un[i]);
            }
            if (!finite) throw std::runtime_error("the state became non-finite");
            copyIn(qn, NQ, s.updQ(), 0);
            copyIn(un, NQ, s.updU(), 0);
            copyIn(z0.data(), nz, s.updZ(sub), zOff);
            s.setTime(k + 1 == n ? t_end : t0 + (k + 1) * h);
            netFresh = false;
        }
        // evaluate at the end state: its results serve the outputs and the next step
        if (realizedLoop)
            system.realize(s, Stage::Acceleration);
        else
            evaluateNet(s);
        return n;
    }

    // The force model at `s` and Simbody's net generalized force f − c(q, u) into `net`.
    // Simbody realizes the tree's position and velocity kinematics only, what its
    // inverse-dynamics operator reads, not the Time, Position and Velocity stages of every
    // subsystem: the stage machinery (and its cache lookups' dynamic casts) cost as much as the
    // kinematics. Force::Gravity needs the Position stage, so its body forces come from
    // `gravityForces`, the same arithmetic on the same kinematics.
    void evaluateNet(State& s) {
        matter.realizePositionKinematics(s);
        matter.realizeVelocityKinematics(s);
        double gen[NQ];
        custom->evaluate(s, gen);
        Vector& applied = scratchApplied;
        applied.resize(NQ);
        copyIn(gen, NQ, applied, 0);
        // a zero-length u̇ makes the operator allocate zeros on every call
        if (zeroUdot.size() != NQ) {
            zeroUdot.resize(NQ);
            zeroUdot = 0;
        }
        matter.calcResidualForceIgnoringConstraints(s, applied, gravityForces(s), zeroUdot, scratchResidual);
        copyOut(scratchResidual, 0, NQ, net);
        for (double& x : net) x = -x;
        netFresh = true;
    }

    // Force::Gravity's body forces (Simbody 3.7's GravityImpl::ensureForceCacheValid, term for
    // term, so the results are the same bits) from the position kinematics alone: m·g at each
    // body's mass centre, as a spatial force at the body origin in Ground.
    const Vector_<SpatialVec>& gravityForces(const State& s) {
        const Vec3 g = gravity.getMagnitude(s) * gravity.getDownDirection(s);
        const int nb = matter.getNumBodies();
        scratchGravity.resize(nb);
        scratchGravity[0] = SpatialVec(Vec3(0), Vec3(0));  // Ground
        for (MobilizedBodyIndex mbx(1); mbx < nb; ++mbx) {
            const MobilizedBody& mobod = matter.getMobilizedBody(mbx);
            const MassProperties& mprops = mobod.getBodyMassProperties(s);
            const Vec3 p_CB_G = mobod.getBodyTransform(s).R() * mprops.getMassCenter();
            const Vec3 F_CB_G = mprops.getMass() * g;
            scratchGravity[mbx] = SpatialVec(p_CB_G % F_CB_G, F_CB_G);
        }
        return scratchGravity;
    }
};

BodySystem::BodySystem(const SystemSpec& spec, rust::Box<ForceModel> forces)
    : impl(new BodySystemImpl(spec, std::move(forces))) {}
BodySystem::~BodySystem() = default;

void BodySystem::set_state(double t, rust::Slice<const double> q, rust::Slice<const double> u,
                           rust::Slice<const double> z, double step_hint) {
    if (!(step_hint > 0)) throw std::invalid_argument("set_state: the step hint must be > 0");
    // Simbody asserts (aborts the host) on an initial step outside [min, max]: the fixed-step
    // method has no hint, the others are clamped to their maximum step
    if (impl->fixedStep <= 0 && impl->integ) {
        step_hint = std::min(step_hint, impl->maxStep);
        impl->integ->setInitialStepSize(step_hint);
    }
    impl->stepHint = step_hint;
    if (!impl->fresh && impl->integ) impl->state = impl->integ->getState();
    impl->fresh = true;
    impl->netFresh = false;
    auto& s = impl->state;
    if (q.size() != NQ || u.size() != NQ || z.size() != size_t(impl->nz))
        throw std::invalid_argument("set_state: wrong sizes");
    s.setTime(t);
    for (int i = 0; i < NQ; ++i) {
        s.updQ()[i] = q[i];
        s.updU()[i] = u[i];
    }
    Vector& zs = s.updZ(impl->general.getMySubsystemIndex());
    for (int i = 0; i < impl->nz; ++i) zs[impl->custom->zOffset() + i] = z[i];
    impl->system.realize(s, Stage::Acceleration);
}

void BodySystem::get_state(rust::Slice<double> q, rust::Slice<double> u, rust::Slice<double> z) const {
    const auto& s = impl->current();
    copyOut(s.getQ(), 0, NQ, q.data());
    copyOut(s.getU(), 0, NQ, u.data());
    copyOut(s.getZ(impl->general.getMySubsystemIndex()), impl->custom->zOffset(), impl->nz, z.data());
}

double BodySystem::time() const { return impl->current().getTime(); }

double BodySystem::predicted_step() const {
    return impl->fresh ? impl->stepHint : impl->integ->getPredictedNextStepSize();
}

int64_t BodySystem::advance(double t_end, rust::Slice<const double> excitation) {
    if (excitation.size() != impl->excitation.size()) throw std::invalid_argument("advance: wrong number of excitations");
    std::copy(excitation.begin(), excitation.end(), impl->excitation.begin());
    if (!impl->integ) return impl->leanAdvance(t_end);
    Integrator& integ = *impl->integ;
    if (impl->fresh) {
        integ.initialize(impl->state);
        impl->fresh = false;
    } else {
        // the excitations changed: restart from the current state
        integ.reinitialize(Stage::Dynamics, false);
    }
    const int before = integ.getNumStepsTaken();
    for (int guard = 0; integ.getTime() < t_end; ++guard) {
        if (guard > 1000000) throw std::runtime_error("the integrator made no progress");
        Integrator::SuccessfulStepStatus st = integ.stepTo(t_end, t_end);
        if (st == Integrator::StartOfContinuousInterval) continue;
        if (integ.isSimulationOver() && integ.getTime() < t_end)
            throw std::runtime_error(std::string("integration stopped: ") +
                                     Integrator::getTerminationReasonString(integ.getTerminationReason()));
    }
    return integ.getNumStepsTaken() - before;
}

double BodySystem::energy() const {
    // the operator loop leaves its state realized to velocities only
    impl->system.realize(impl->current(), Stage::Dynamics);
    return impl->system.calcEnergy(impl->current());
}

int64_t BodySystem::force_evaluations() const { return impl->evaluations; }

void BodySystem::simbody_mass_matrix(rust::Slice<double> m) const {
    if (m.size() != size_t(NQ * NQ)) throw std::invalid_argument("simbody_mass_matrix: 81 numbers expected");
    const State& s = impl->current();
    impl->system.realize(s, Stage::Position);
    Matrix M;
    impl->matter.calcM(s, M);
    for (int i = 0; i < NQ; ++i)
        for (int j = 0; j < NQ; ++j) m[NQ * i + j] = M(i, j);
}

std::unique_ptr<BodySystem> new_body_system(const SystemSpec& spec, rust::Box<ForceModel> forces) {
    return std::unique_ptr<BodySystem>(new BodySystem(spec, std::move(forces)));
}

}  // namespace gait
