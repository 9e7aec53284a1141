//! One FMU instance: the FMI 2.0 co-simulation state machine around a [`Model`].
//!
//! Calls that are wrong (bad arguments, wrong mode, unknown reference, NaN) return fmi2Error,
//! log why, and change nothing, so the instance stays usable. A model failure in a step moves the
//! instance to the step-failed (discard) or error mode; `fmi2SetFMUstate` or `fmi2Reset` recover.

use crate::ffi::Fmi2Status;
use crate::state::{decode_instance, encode_instance, SavedInstance};
use crate::{BaseType, Causality, Context, Logger, Model, StepOutcome, Values, Variability, Variable};

/// The FMI 2.0 co-simulation modes (StepCanceled never occurs: steps are synchronous).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    Instantiated = 0,
    InitializationMode = 1,
    StepComplete = 2,
    StepFailed = 3,
    Terminated = 4,
    Error = 5,
}

impl Mode {
    fn from_u8(m: u8) -> Option<Mode> {
        use Mode::*;
        [
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            Terminated,
            Error,
        ]
        .into_iter()
        .find(|x| *x as u8 == m)
    }
}

/// A call refused or failed: the status to return and the message to log.
#[derive(Debug, Clone, PartialEq)]
pub struct CallError {
    pub status: Fmi2Status,
    pub message: String,
}

pub type CallResult<T = ()> = Result<T, CallError>;

pub(crate) fn error<T>(message: impl Into<String>) -> CallResult<T> {
    Err(CallError {
        status: Fmi2Status::Error,
        message: message.into(),
    })
}

/// A snapshot for `fmi2GetFMUstate`: the serialized instance (so serializing it is a copy).
pub struct Snapshot {
    pub(crate) bytes: Vec<u8>,
}

impl Snapshot {
    /// The serialized form (what fmi2SerializeFMUstate writes).
    pub fn bytes(&self) -> &[u8] {
        &self.bytes
    }
}

/// Relative tolerance on the communication point: importers accumulate time in floating point
/// (fmpy sends 0.009999999999999998 for 0.01).
const TIME_TOLERANCE: f64 = 1e-9;

pub struct Instance<M: Model> {
    pub(crate) logger: Logger,
    context: Context,
    mode: Mode,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    values: Values,
    /// The start values (the archive's, [`crate::start_values`]), for fmi2Reset.
    start: Values,
    /// Parameters or inputs changed in initialization mode since the model last initialized.
    init_dirty: bool,
    /// the importer calls the FMI 3.0 functions: messages name those
    fmi3: bool,
    /// For each value reference, the last one of the run of consecutive references of its type
    /// that it is in: a read of consecutive references (a master reads all outputs every step)
    /// checks one reference per run instead of each.
    same_type_until: Vec<u32>,
    model: M,
}

/// [`Instance::same_type_until`] of a model's variables (indexed by value reference).
fn same_type_runs(variables: &[Variable]) -> Vec<u32> {
    let mut until = vec![0; variables.len()];
    for i in (0..variables.len()).rev() {
        let continues = variables
            .get(i + 1)
            .is_some_and(|next| next.base_type == variables[i].base_type);
        until[i] = if continues { until[i + 1] } else { i as u32 };
    }
    until
}

impl<M: Model> Instance<M> {
    pub fn new(context: Context, logger: Logger) -> Result<Self, String> {
        let start = crate::start_values::start_values(M::info(), context.resources.as_deref())?;
        let model = M::new(&context)?;
        Ok(Instance {
            logger,
            context,
            mode: Mode::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            values: start.clone(),
            start,
            fmi3: false,
            init_dirty: true,
            same_type_until: same_type_runs(M::info().variables),
            model,
        })
    }

    /// Name the FMI 3.0 functions in messages (an instance made by `fmi3InstantiateCoSimulation`).
    pub(crate) fn speak_fmi3(&mut self) {
        self.fmi3 = true;
    }

    /// A function's name in the standard the importer uses: `fmi2DoStep` or `fmi3DoStep` (FMI
    /// 3.0 sets the experiment up on entering initialization, and spells FMUState).
    /// Borrowed in FMI 2.0: `fmi2DoStep` asks for its name on every step.
    fn n(&self, fmi2: &'static str) -> std::borrow::Cow<'static, str> {
        if !self.fmi3 {
            return fmi2.into();
        }
        match fmi2 {
            "fmi2SetupExperiment" => "fmi3EnterInitializationMode".into(),
            other => other.replacen("fmi2", "fmi3", 1).replace("FMUstate", "FMUState").into(),
        }
    }

    pub fn mode(&self) -> Mode {
        self.mode
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn values(&self) -> &Values {
        &self.values
    }

    pub fn model(&self) -> &M {
        &self.model
    }

    fn require(&self, call: &str, allowed: &[Mode]) -> CallResult {
        if allowed.contains(&self.mode) {
            Ok(())
        } else {
            error(format!(
                "{call} is not allowed in mode {:?} (allowed: {allowed:?})",
                self.mode
            ))
        }
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> CallResult {
        let call = self.n("fmi2SetupExperiment");
        self.require(&call, &[Mode::Instantiated])?;
        if !start.is_finite() {
            return error(format!("{call}: startTime {start} is not finite"));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return error(format!(
                    "{call}: stopTime {stop} is not a finite time >= startTime {start}"
                ));
            }
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return error(format!("{call}: tolerance {tol} must be finite and > 0"));
            }
        }
        self.start_time = start;
        self.time = start;
        self.stop_time = stop;
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.require(&self.n("fmi2EnterInitializationMode"), &[Mode::Instantiated])?;
        self.mode = Mode::InitializationMode;
        self.init_dirty = true;
        self.logger.event("entered initialization mode");
        Ok(())
    }

    fn initialize_model(&mut self) -> CallResult {
        if self.init_dirty {
            self.model
                .initialize(self.start_time, &mut self.values, &self.logger)
                .or_else(|e| error(format!("initialization failed: {e}")))?;
            self.init_dirty = false;
        }
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.require(&self.n("fmi2ExitInitializationMode"), &[Mode::InitializationMode])?;
        self.init_dirty = true;
        self.initialize_model()?;
        self.mode = Mode::StepComplete;
        self.logger.event(&format!("initialized at t = {}", self.time));
        Ok(())
    }

    pub fn terminate(&mut self) -> CallResult {
        self.require(&self.n("fmi2Terminate"), &[Mode::StepComplete, Mode::StepFailed])?;
        self.mode = Mode::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> CallResult {
        let call = self.n("fmi2Reset");
        let model = M::new(&self.context).or_else(|e| error(format!("{call}: {e}")))?;
        self.model = model;
        self.values = self.start.clone();
        self.mode = Mode::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.init_dirty = true;
        self.logger.event("reset to the instantiated state");
        Ok(())
    }

    /// The variable of `vr`, if it has type `ty`. Inline, with the message built out of line:
    /// an importer looks up hundreds of references on every step.
    #[inline]
    fn lookup(&self, call: &str, vr: u32, ty: BaseType) -> CallResult<&'static Variable> {
        match M::info().variable(vr) {
            Some(v) if v.base_type == ty => Ok(v),
            found => Self::refused_lookup(call, vr, ty, found),
        }
    }

    #[cold]
    #[inline(never)]
    fn refused_lookup(
        call: &str,
        vr: u32,
        ty: BaseType,
        found: Option<&'static Variable>,
    ) -> CallResult<&'static Variable> {
        match found {
            None => error(format!(
                "{call}: unknown value reference {vr} (this FMU has 0..{})",
                M::info().variables.len()
            )),
            Some(v) => error(format!(
                "{call}: variable {:?} (value reference {vr}) is {}, not {}",
                v.name,
                v.base_type.name(),
                ty.name()
            )),
        }
    }

    /// Read values of type `ty`; Booleans and Integers come back as exact f64.
    pub fn get(&mut self, call: &str, ty: BaseType, vrs: &[u32], out: &mut [f64]) -> CallResult {
        self.get_into(call, ty, vrs, out, |x| x)
    }

    /// Read values of type `ty` into `out`, each converted from its stored f64. Every reference
    /// is checked before any value is written. Allocation-free: an importer reads hundreds of
    /// outputs every step, and a per-call vector cost more than the reads.
    pub fn get_into<T>(
        &mut self,
        call: &str,
        ty: BaseType,
        vrs: &[u32],
        out: &mut [T],
        convert: impl Fn(f64) -> T,
    ) -> CallResult {
        use Mode::*;
        self.require(call, &[InitializationMode, StepComplete, StepFailed, Terminated, Error])?;
        let mut i = 0;
        while i < vrs.len() {
            self.lookup(call, vrs[i], ty)?;
            // the references after it that continue its run of one type are as valid as it is
            let until = self.same_type_until[vrs[i] as usize];
            i += 1;
            while i < vrs.len() && vrs[i] == vrs[i - 1] + 1 && vrs[i] <= until {
                i += 1;
            }
        }
        let computed = || {
            vrs.iter().any(|&vr| {
                matches!(
                    M::info().variables[vr as usize].causality,
                    Causality::Output | Causality::Local | Causality::CalculatedParameter
                )
            })
        };
        if self.mode == InitializationMode && computed() {
            self.initialize_model()?;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = convert(self.values.get(vr));
        }
        Ok(())
    }

    #[inline]
    fn check_settable(&self, call: &str, v: &Variable) -> CallResult {
        let ok = match (v.causality, v.variability) {
            (_, Variability::Constant) => false,
            (Causality::Input, _) => true,
            (Causality::Parameter, Variability::Tunable) => true,
            (Causality::Parameter, Variability::Fixed) => {
                matches!(self.mode, Mode::Instantiated | Mode::InitializationMode)
            }
            _ => false,
        };
        if ok {
            Ok(())
        } else {
            self.refused_setting(call, v)
        }
    }

    #[cold]
    #[inline(never)]
    fn refused_setting(&self, call: &str, v: &Variable) -> CallResult {
        let why = match (v.causality, v.variability) {
            (Causality::Parameter, Variability::Fixed) => {
                format!(
                    "it is a fixed parameter: settable only before {}",
                    self.n("fmi2ExitInitializationMode")
                )
            }
            (c, var) => format!("its causality is {c:?} and variability {var:?}"),
        };
        error(format!(
            "{call}: cannot set {:?} in mode {:?}: {why}",
            v.name, self.mode
        ))
    }

    /// A finite Real within its range passes inline; anything else goes through
    /// [`Variable::refuses`].
    #[inline]
    fn check_value(call: &str, v: &Variable, x: f64) -> CallResult {
        if v.base_type == BaseType::Real && x.is_finite() && x >= v.min && x <= v.max {
            return Ok(());
        }
        Self::refused_value(call, v, x)
    }

    #[cold]
    #[inline(never)]
    fn refused_value(call: &str, v: &Variable, x: f64) -> CallResult {
        match v.refuses(x) {
            Some(why) => error(format!("{call}: value {x} for {:?} {why}", v.name)),
            None => Ok(()),
        }
    }

    /// Set values of type `ty`; all are checked before any is applied.
    pub fn set(&mut self, call: &str, ty: BaseType, vrs: &[u32], values: &[f64]) -> CallResult {
        self.set_from(call, ty, vrs, values, |x| x)
    }

    /// Set values of type `ty`, each converted to f64; all are checked before any is applied.
    /// Allocation-free unless a tunable parameter is among them (its old value is kept until the
    /// model's cross-rules accept the new one).
    pub fn set_from<T: Copy>(
        &mut self,
        call: &str,
        ty: BaseType,
        vrs: &[u32],
        values: &[T],
        convert: impl Fn(T) -> f64,
    ) -> CallResult {
        use Mode::*;
        self.require(call, &[Instantiated, InitializationMode, StepComplete])?;
        let mut parameter = false;
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.lookup(call, vr, ty)?;
            self.check_settable(call, v)?;
            Self::check_value(call, v, convert(x))?;
            parameter |= v.causality == Causality::Parameter;
        }
        let tunable = self.mode == StepComplete && parameter;
        let before: Vec<f64> = if tunable {
            vrs.iter().map(|&vr| self.values.get(vr)).collect()
        } else {
            Vec::new()
        };
        for (&vr, &x) in vrs.iter().zip(values) {
            self.values.set(vr, convert(x));
        }
        // a tunable parameter takes effect at the next step: its cross-rules are checked now (in
        // initialization mode a set may pass through invalid combinations on the way, and
        // fmi2ExitInitializationMode checks them all)
        if tunable {
            if let Err(why) = M::check(&self.values) {
                for (&vr, x) in vrs.iter().zip(before) {
                    self.values.set(vr, x);
                }
                return error(format!("{call}: refused, nothing changed: {why}"));
            }
        }
        if !vrs.is_empty() && self.mode == InitializationMode {
            self.init_dirty = true;
        }
        Ok(())
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        let call = self.n("fmi2DoStep");
        if self.mode != Mode::StepComplete {
            let (enter, exit, restore) = (
                self.n("fmi2EnterInitializationMode"),
                self.n("fmi2ExitInitializationMode"),
                self.n("fmi2SetFMUstate"),
            );
            let hint = match self.mode {
                Mode::Instantiated | Mode::InitializationMode => format!(": initialize first ({enter}, {exit})"),
                Mode::StepFailed => format!(": the last step was discarded; restore a state ({restore}) or reset"),
                Mode::Error => format!(": the instance is in error; restore a state ({restore}) or reset"),
                _ => String::new(),
            };
            return error(format!("{call} is not allowed in mode {:?}{hint}", self.mode));
        }
        if !(h.is_finite() && h > 0.0) {
            return error(format!("{call}: communicationStepSize {h} must be finite and > 0"));
        }
        if !t.is_finite() || (t - self.time).abs() > TIME_TOLERANCE * self.time.abs().max(1.0) {
            return error(format!(
                "{call}: step starts at currentCommunicationPoint {t}, but the FMU is at time {}",
                self.time
            ));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + TIME_TOLERANCE * stop.abs().max(1.0) {
                return error(format!("{call}: step to {} goes past stopTime {stop}", t + h));
            }
        }
        match self.model.do_step(t, h, &mut self.values, &self.logger) {
            StepOutcome::Ok => {
                self.time = t + h;
                Ok(())
            }
            StepOutcome::Discard(why) => {
                self.mode = Mode::StepFailed;
                Err(CallError {
                    status: Fmi2Status::Discard,
                    message: format!("step at t = {t} discarded: {why}"),
                })
            }
            StepOutcome::Error(why) => {
                self.mode = Mode::Error;
                error(format!("step at t = {t} failed: {why}"))
            }
        }
    }

    /// After a panic inside the model: nothing can be trusted until a state is restored.
    pub(crate) fn poison(&mut self) {
        self.mode = Mode::Error;
    }

    pub fn save_state(&self) -> Snapshot {
        let saved = SavedInstance {
            format_version: crate::state::FORMAT_VERSION,
            guid: M::info().guid.to_string(),
            mode: self.mode as u8,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            values: self.values.as_slice().to_vec(),
            model: self.model.save(),
        };
        Snapshot {
            bytes: encode_instance(&saved),
        }
    }

    /// Check serialized bytes without applying them (fmi2DeSerializeFMUstate).
    pub fn check_serialized(bytes: &[u8]) -> CallResult<Snapshot> {
        Self::decode(bytes)?;
        Ok(Snapshot { bytes: bytes.to_vec() })
    }

    fn decode(bytes: &[u8]) -> CallResult<(SavedInstance, Mode)> {
        let saved = decode_instance(bytes, M::info().guid).or_else(error)?;
        let n = M::info().variables.len();
        if saved.values.len() != n {
            return error(format!(
                "FMU state holds {} values, this FMU has {n} variables",
                saved.values.len()
            ));
        }
        let Some(mode) = Mode::from_u8(saved.mode) else {
            return error(format!("FMU state holds an unknown mode {}", saved.mode));
        };
        if !saved.time.is_finite() || !saved.start_time.is_finite() || saved.stop_time.is_some_and(|t| !t.is_finite()) {
            return error("FMU state holds a time that is not finite");
        }
        // a checksum only says the bytes are whole, not that they are sane: every settable value
        // must be one a set would have accepted
        for v in M::info().variables.iter() {
            let x = saved.values[v.vr as usize];
            let why = v
                .refuses(x)
                .filter(|_| matches!(v.causality, Causality::Parameter | Causality::Input));
            if let Some(why) = why {
                return error(format!("FMU state holds {x} for {:?}, which {why}", v.name));
            }
        }
        if mode != Mode::Instantiated {
            M::check(&Values::from_vec(saved.values.clone()))
                .or_else(|why| error(format!("FMU state holds parameters that break a rule: {why}")))?;
        }
        Ok((saved, mode))
    }

    pub fn restore_state(&mut self, snapshot: &Snapshot) -> CallResult {
        let (saved, mode) = Self::decode(&snapshot.bytes)?;
        let values = Values::from_vec(saved.values);
        self.model
            .restore(&saved.model, &values)
            .or_else(|e| error(format!("FMU state: the model state does not fit: {e}")))?;
        self.mode = mode;
        self.time = saved.time;
        self.start_time = saved.start_time;
        self.stop_time = saved.stop_time;
        self.values = values;
        self.init_dirty = true;
        self.logger
            .event(&format!("state restored at t = {} in mode {mode:?}", self.time));
        Ok(())
    }

    pub(crate) fn set_debug_logging(&mut self, on: bool, categories: Vec<String>) -> CallResult {
        for c in &categories {
            if !M::info().log_categories.contains(&c.as_str()) {
                return error(format!(
                    "{}: unknown log category {c:?} (known: {:?})",
                    self.n("fmi2SetDebugLogging"),
                    M::info().log_categories
                ));
            }
        }
        self.logger.set_debug_logging(on, categories);
        Ok(())
    }
}
