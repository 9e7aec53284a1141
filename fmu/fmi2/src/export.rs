//! `export_fmu!`: the `#[no_mangle]` FMI 2.0 and FMI 3.0 co-simulation symbols of a model's
//! cdylib (one library serves the FMU's FMI 2.0 and FMI 3.0 archives; [`crate::api3`]).
//!
//! Every function of both standards is exported, also the unsupported ones (they return an
//! error status with a reason): importers such as fmpy resolve all of them when loading.

/// Export all FMI 2.0 co-simulation functions for a [`crate::Model`] type. Use once per cdylib.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        mod __fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use super::*;
            use std::os::raw::{c_char, c_int};
            use $crate::api;
            #[allow(unused_imports)]
            use $crate::ffi::*;
            type M = $model;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                api::get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                api::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: Fmi2Component,
                on: Fmi2Boolean,
                n: usize,
                cats: *const Fmi2String,
            ) -> Fmi2Status {
                api::set_debug_logging::<M>(c, on, n, cats)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: Fmi2String,
                fmu_type: c_int,
                guid: Fmi2String,
                resources: Fmi2String,
                functions: *const Fmi2CallbackFunctions,
                visible: Fmi2Boolean,
                logging_on: Fmi2Boolean,
            ) -> Fmi2Component {
                api::instantiate::<M>(name, fmu_type, guid, resources, functions, visible, logging_on)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
                api::free_instance::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: Fmi2Component,
                tol_defined: Fmi2Boolean,
                tol: f64,
                start: f64,
                stop_defined: Fmi2Boolean,
                stop: f64,
            ) -> Fmi2Status {
                api::setup_experiment::<M>(c, tol_defined, tol, start, stop_defined, stop)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
                api::enter_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
                api::exit_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
                api::terminate::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
                api::reset::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *mut Fmi2Real,
            ) -> Fmi2Status {
                api::get_real::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *mut Fmi2Integer,
            ) -> Fmi2Status {
                api::get_integer::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                api::get_boolean::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *mut Fmi2String,
            ) -> Fmi2Status {
                api::get_string::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *const Fmi2Real,
            ) -> Fmi2Status {
                api::set_real::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *const Fmi2Integer,
            ) -> Fmi2Status {
                api::set_integer::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *const Fmi2Boolean,
            ) -> Fmi2Status {
                api::set_boolean::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                v: *const Fmi2String,
            ) -> Fmi2Status {
                api::set_string::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, s: *mut Fmi2FmuState) -> Fmi2Status {
                api::get_fmu_state::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, s: Fmi2FmuState) -> Fmi2Status {
                api::set_fmu_state::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: Fmi2Component, s: *mut Fmi2FmuState) -> Fmi2Status {
                api::free_fmu_state::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: Fmi2Component,
                s: Fmi2FmuState,
                size: *mut usize,
            ) -> Fmi2Status {
                api::serialized_fmu_state_size::<M>(c, s, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: Fmi2Component,
                s: Fmi2FmuState,
                bytes: *mut Fmi2Byte,
                size: usize,
            ) -> Fmi2Status {
                api::serialize_fmu_state::<M>(c, s, bytes, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: Fmi2Component,
                bytes: *const Fmi2Byte,
                size: usize,
                s: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                api::deserialize_fmu_state::<M>(c, bytes, size, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: Fmi2Component,
                _unknown: *const Fmi2ValueReference,
                _n_unknown: usize,
                _known: *const Fmi2ValueReference,
                _n_known: usize,
                _dv_known: *const Fmi2Real,
                _dv_unknown: *mut Fmi2Real,
            ) -> Fmi2Status {
                api::unsupported::<M>(
                    c,
                    "fmi2GetDirectionalDerivative",
                    "not provided (providesDirectionalDerivative=false)",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: Fmi2Component,
                _vr: *const Fmi2ValueReference,
                _n: usize,
                _order: *const Fmi2Integer,
                _value: *const Fmi2Real,
            ) -> Fmi2Status {
                api::unsupported::<M>(
                    c,
                    "fmi2SetRealInputDerivatives",
                    "inputs are held constant over a step (canInterpolateInputs=false)",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: Fmi2Component,
                _vr: *const Fmi2ValueReference,
                _n: usize,
                _order: *const Fmi2Integer,
                _value: *mut Fmi2Real,
            ) -> Fmi2Status {
                api::unsupported::<M>(
                    c,
                    "fmi2GetRealOutputDerivatives",
                    "not provided (maxOutputDerivativeOrder=0)",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: Fmi2Component,
                t: f64,
                h: f64,
                no_set_prior: Fmi2Boolean,
            ) -> Fmi2Status {
                api::do_step::<M>(c, t, h, no_set_prior)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
                api::cancel_step::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(c: Fmi2Component, kind: c_int, v: *mut Fmi2Status) -> Fmi2Status {
                api::get_status::<M>(c, kind, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(c: Fmi2Component, kind: c_int, v: *mut Fmi2Real) -> Fmi2Status {
                api::get_real_status::<M>(c, kind, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: Fmi2Component,
                _kind: c_int,
                _v: *mut Fmi2Integer,
            ) -> Fmi2Status {
                api::unsupported::<M>(
                    c,
                    "fmi2GetIntegerStatus",
                    "no Integer status kind is defined for co-simulation",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: Fmi2Component,
                kind: c_int,
                v: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                api::get_boolean_status::<M>(c, kind, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: Fmi2Component,
                _kind: c_int,
                _v: *mut Fmi2String,
            ) -> Fmi2Status {
                api::unsupported::<M>(
                    c,
                    "fmi2GetStringStatus",
                    "fmi2PendingStatus never applies: steps are synchronous",
                )
            }
        }
        mod __fmi3_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
            use super::*;
            use std::os::raw::{c_char, c_int, c_void};
            use $crate::api;
            use $crate::api3::{self, Fmi3Boolean, Fmi3Instance};
            #[allow(unused_imports)]
            use $crate::ffi::*;
            type M = $model;

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                api3::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: Fmi3Instance,
                on: Fmi3Boolean,
                n: usize,
                cats: *const *const c_char,
            ) -> Fmi2Status {
                api::set_debug_logging::<M>(c, on as Fmi2Boolean, n, cats)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                _name: *const c_char,
                _token: *const c_char,
                _resources: *const c_char,
                _visible: Fmi3Boolean,
                _logging_on: Fmi3Boolean,
                _env: *mut c_void,
                _log: Fmi3LogMessageCallback,
            ) -> Fmi3Instance {
                std::ptr::null_mut()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: *const c_char,
                token: *const c_char,
                resources: *const c_char,
                visible: Fmi3Boolean,
                logging_on: Fmi3Boolean,
                event_mode_used: Fmi3Boolean,
                early_return_allowed: Fmi3Boolean,
                required: *const u32,
                n_required: usize,
                env: *mut c_void,
                log: Fmi3LogMessageCallback,
                intermediate: *mut c_void,
            ) -> Fmi3Instance {
                api3::instantiate_co_simulation::<M>(
                    name,
                    token,
                    resources,
                    visible,
                    logging_on,
                    event_mode_used,
                    early_return_allowed,
                    required,
                    n_required,
                    env,
                    log,
                    intermediate,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                _name: *const c_char,
                _token: *const c_char,
                _resources: *const c_char,
                _visible: Fmi3Boolean,
                _logging_on: Fmi3Boolean,
                _env: *mut c_void,
                _log: Fmi3LogMessageCallback,
                _clock_update: *mut c_void,
                _lock: *mut c_void,
                _unlock: *mut c_void,
            ) -> Fmi3Instance {
                std::ptr::null_mut()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(c: Fmi3Instance) {
                api::free_instance::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: Fmi3Instance,
                tol_defined: Fmi3Boolean,
                tol: f64,
                start: f64,
                stop_defined: Fmi3Boolean,
                stop: f64,
            ) -> Fmi2Status {
                api3::enter_initialization_mode::<M>(c, tol_defined, tol, start, stop_defined, stop)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(c: Fmi3Instance) -> Fmi2Status {
                api::exit_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(c: Fmi3Instance) -> Fmi2Status {
                api::terminate::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(c: Fmi3Instance) -> Fmi2Status {
                api::reset::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                c: Fmi3Instance,
                t: f64,
                h: f64,
                no_set_prior: Fmi3Boolean,
                event_handling_needed: *mut Fmi3Boolean,
                terminate: *mut Fmi3Boolean,
                early_return: *mut Fmi3Boolean,
                last_successful_time: *mut f64,
            ) -> Fmi2Status {
                api3::do_step::<M>(
                    c,
                    t,
                    h,
                    no_set_prior,
                    event_handling_needed,
                    terminate,
                    early_return,
                    last_successful_time,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(c: Fmi3Instance, s: *mut Fmi2FmuState) -> Fmi2Status {
                api::get_fmu_state::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(c: Fmi3Instance, s: Fmi2FmuState) -> Fmi2Status {
                api::set_fmu_state::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(c: Fmi3Instance, s: *mut Fmi2FmuState) -> Fmi2Status {
                api::free_fmu_state::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: Fmi3Instance,
                s: Fmi2FmuState,
                size: *mut usize,
            ) -> Fmi2Status {
                api::serialized_fmu_state_size::<M>(c, s, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: Fmi3Instance,
                s: Fmi2FmuState,
                bytes: *mut Fmi2Byte,
                size: usize,
            ) -> Fmi2Status {
                api::serialize_fmu_state::<M>(c, s, bytes, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: Fmi3Instance,
                bytes: *const Fmi2Byte,
                size: usize,
                s: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                api::deserialize_fmu_state::<M>(c, bytes, size, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat64(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                v: *mut f64,
                nv: usize,
            ) -> Fmi2Status {
                api3::get::<M, f64>(c, "fmi3GetFloat64", $crate::BaseType::Real, vr, nvr, v, nv, |x| x)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat64(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                v: *const f64,
                nv: usize,
            ) -> Fmi2Status {
                api3::set::<M, f64>(c, "fmi3SetFloat64", $crate::BaseType::Real, vr, nvr, v, nv, |x| x)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt32(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                v: *mut i32,
                nv: usize,
            ) -> Fmi2Status {
                api3::get::<M, i32>(
                    c,
                    "fmi3GetInt32",
                    $crate::BaseType::Integer,
                    vr,
                    nvr,
                    v,
                    nv,
                    |x| x as i32,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt32(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                v: *const i32,
                nv: usize,
            ) -> Fmi2Status {
                api3::set::<M, i32>(
                    c,
                    "fmi3SetInt32",
                    $crate::BaseType::Integer,
                    vr,
                    nvr,
                    v,
                    nv,
                    |x| x as f64,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt64(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                v: *mut i64,
                nv: usize,
            ) -> Fmi2Status {
                api3::get::<M, i64>(
                    c,
                    "fmi3GetInt64",
                    $crate::BaseType::Integer,
                    vr,
                    nvr,
                    v,
                    nv,
                    |x| x as i64,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt64(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                v: *const i64,
                nv: usize,
            ) -> Fmi2Status {
                api3::set::<M, i64>(
                    c,
                    "fmi3SetInt64",
                    $crate::BaseType::Integer,
                    vr,
                    nvr,
                    v,
                    nv,
                    |x| x as f64,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBoolean(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                v: *mut u8,
                nv: usize,
            ) -> Fmi2Status {
                api3::get::<M, u8>(
                    c,
                    "fmi3GetBoolean",
                    $crate::BaseType::Boolean,
                    vr,
                    nvr,
                    v,
                    nv,
                    |x| (x != 0.0) as u8,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBoolean(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                v: *const u8,
                nv: usize,
            ) -> Fmi2Status {
                api3::set::<M, u8>(
                    c,
                    "fmi3SetBoolean",
                    $crate::BaseType::Boolean,
                    vr,
                    nvr,
                    v,
                    nv,
                    |x| if x != 0 { 1.0 } else { 0.0 },
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat32(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                _v: *mut f32,
                _nv: usize,
            ) -> Fmi2Status {
                api3::no_such_type::<M>(c, "fmi3GetFloat32", "Float32", vr, nvr)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat32(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                _v: *const f32,
                _nv: usize,
            ) -> Fmi2Status {
                api3::no_such_type::<M>(c, "fmi3SetFloat32", "Float32", vr, nvr)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt8(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                _v: *mut i8,
                _nv: usize,
            ) -> Fmi2Status {
                api3::no_such_type::<M>(c, "fmi3GetInt8", "Int8", vr, nvr)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt8(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                _v: *const i8,
                _nv: usize,
            ) -> Fmi2Status {
                api3::no_such_type::<M>(c, "fmi3SetInt8", "Int8", vr, nvr)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt8(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                _v: *mut u8,
                _nv: usize,
            ) -> Fmi2Status {
                api3::no_such_type::<M>(c, "fmi3GetUInt8", "UInt8", vr, nvr)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt8(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                _v: *const u8,
                _nv: usize,
            ) -> Fmi2Status {
                api3::no_such_type::<M>(c, "fmi3SetUInt8", "UInt8", vr, nvr)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt16(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                _v: *mut i16,
                _nv: usize,
            ) -> Fmi2Status {
                api3::no_such_type::<M>(c, "fmi3GetInt16", "Int16", vr, nvr)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt16(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                _v: *const i16,
                _nv: usize,
            ) -> Fmi2Status {
                api3::no_such_type::<M>(c, "fmi3SetInt16", "Int16", vr, nvr)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt16(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                _v: *mut u16,
                _nv: usize,
            ) -> Fmi2Status {
                api3::no_such_type::<M>(c, "fmi3GetUInt16", "UInt16", vr, nvr)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt16(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                _v: *const u16,
                _nv: usize,
            ) -> Fmi2Status {
                api3::no_such_type::<M>(c, "fmi3SetUInt16", "UInt16", vr, nvr)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt32(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                _v: *mut u32,
                _nv: usize,
            ) -> Fmi2Status {
                api3::no_such_type::<M>(c, "fmi3GetUInt32", "UInt32", vr, nvr)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt32(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                _v: *const u32,
                _nv: usize,
            ) -> Fmi2Status {
                api3::no_such_type::<M>(c, "fmi3SetUInt32", "UInt32", vr, nvr)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt64(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                _v: *mut u64,
                _nv: usize,
            ) -> Fmi2Status {
                api3::no_such_type::<M>(c, "fmi3GetUInt64", "UInt64", vr, nvr)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt64(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                _v: *const u64,
                _nv: usize,
            ) -> Fmi2Status {
                api3::no_such_type::<M>(c, "fmi3SetUInt64", "UInt64", vr, nvr)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                _v: *mut *const c_char,
                _nv: usize,
            ) -> Fmi2Status {
                api3::no_such_type::<M>(c, "fmi3GetString", "String", vr, nvr)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                c: Fmi3Instance,
                vr: *const u32,
                nvr: usize,
                _v: *const *const c_char,
                _nv: usize,
            ) -> Fmi2Status {
                api3::no_such_type::<M>(c, "fmi3SetString", "String", vr, nvr)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: Fmi3Instance,
                _vr: *const u32,
                _nvr: usize,
                _sizes: *mut usize,
                _v: *mut *const u8,
                _nv: usize,
            ) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3GetBinary", "no variable is Binary")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: Fmi3Instance,
                _vr: *const u32,
                _nvr: usize,
                _sizes: *const usize,
                _v: *const *const u8,
                _nv: usize,
            ) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3SetBinary", "no variable is Binary")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                c: Fmi3Instance,
                _vr: *const u32,
                _nvr: usize,
                _v: *mut u8,
            ) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3GetClock", "no variable is a clock")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                c: Fmi3Instance,
                _vr: *const u32,
                _nvr: usize,
                _v: *const u8,
            ) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3SetClock", "no variable is a clock")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                c: Fmi3Instance,
                _vr: u32,
                _n: *mut usize,
            ) -> Fmi2Status {
                api3::unsupported::<M>(
                    c,
                    "fmi3GetNumberOfVariableDependencies",
                    "dependencies are in the model description only",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                c: Fmi3Instance,
                _vr: u32,
                _e: *mut usize,
                _i: *mut u32,
                _ei: *mut usize,
                _k: *mut c_int,
                _n: usize,
            ) -> Fmi2Status {
                api3::unsupported::<M>(
                    c,
                    "fmi3GetVariableDependencies",
                    "dependencies are in the model description only",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                c: Fmi3Instance,
                _u: *const u32,
                _nu: usize,
                _k: *const u32,
                _nk: usize,
                _s: *const f64,
                _ns: usize,
                _o: *mut f64,
                _no: usize,
            ) -> Fmi2Status {
                api3::unsupported::<M>(
                    c,
                    "fmi3GetDirectionalDerivative",
                    "not provided (providesDirectionalDerivatives=false)",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                c: Fmi3Instance,
                _u: *const u32,
                _nu: usize,
                _k: *const u32,
                _nk: usize,
                _s: *const f64,
                _ns: usize,
                _o: *mut f64,
                _no: usize,
            ) -> Fmi2Status {
                api3::unsupported::<M>(
                    c,
                    "fmi3GetAdjointDerivative",
                    "not provided (providesAdjointDerivatives=false)",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: Fmi3Instance) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3EnterConfigurationMode", "no structural parameters")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: Fmi3Instance) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3ExitConfigurationMode", "no structural parameters")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                c: Fmi3Instance,
                _vr: *const u32,
                _nvr: usize,
                _i: *mut f64,
                _q: *mut c_int,
            ) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3GetIntervalDecimal", "no clocks")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                c: Fmi3Instance,
                _vr: *const u32,
                _nvr: usize,
                _counters: *mut u64,
                _r: *mut u64,
                _q: *mut c_int,
            ) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3GetIntervalFraction", "no clocks")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                c: Fmi3Instance,
                _vr: *const u32,
                _nvr: usize,
                _s: *mut f64,
            ) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3GetShiftDecimal", "no clocks")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                c: Fmi3Instance,
                _vr: *const u32,
                _nvr: usize,
                _counters: *mut u64,
                _r: *mut u64,
            ) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3GetShiftFraction", "no clocks")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                c: Fmi3Instance,
                _vr: *const u32,
                _nvr: usize,
                _i: *const f64,
            ) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3SetIntervalDecimal", "no clocks")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                c: Fmi3Instance,
                _vr: *const u32,
                _nvr: usize,
                _counters: *const u64,
                _r: *const u64,
            ) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3SetIntervalFraction", "no clocks")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                c: Fmi3Instance,
                _vr: *const u32,
                _nvr: usize,
                _s: *const f64,
            ) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3SetShiftDecimal", "no clocks")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                c: Fmi3Instance,
                _vr: *const u32,
                _nvr: usize,
                _counters: *const u64,
                _r: *const u64,
            ) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3SetShiftFraction", "no clocks")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: Fmi3Instance) -> Fmi2Status {
                api3::unsupported::<M>(
                    c,
                    "fmi3EvaluateDiscreteStates",
                    "no event mode (hasEventMode=false)",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                c: Fmi3Instance,
                _a: *mut u8,
                _b: *mut u8,
                _states_changed: *mut u8,
                _d: *mut u8,
                _e: *mut u8,
                _t: *mut f64,
            ) -> Fmi2Status {
                api3::unsupported::<M>(
                    c,
                    "fmi3UpdateDiscreteStates",
                    "no event mode (hasEventMode=false)",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterEventMode(c: Fmi3Instance) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3EnterEventMode", "no event mode (hasEventMode=false)")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterStepMode(c: Fmi3Instance) -> Fmi2Status {
                api3::unsupported::<M>(
                    c,
                    "fmi3EnterStepMode",
                    "the instance is in step mode after initialization (no event mode)",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                c: Fmi3Instance,
                _vr: *const u32,
                _nvr: usize,
                _o: *const i32,
                _v: *mut f64,
                _nv: usize,
            ) -> Fmi2Status {
                api3::unsupported::<M>(
                    c,
                    "fmi3GetOutputDerivatives",
                    "not provided (maxOutputDerivativeOrder=0)",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: Fmi3Instance) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3EnterContinuousTimeMode", "a co-simulation FMU only")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                c: Fmi3Instance,
                _n: u8,
                _e: *mut u8,
                _t: *mut u8,
            ) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3CompletedIntegratorStep", "a co-simulation FMU only")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(c: Fmi3Instance, _t: f64) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3SetTime", "a co-simulation FMU only")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetContinuousStates(c: Fmi3Instance, _x: *const f64, _n: usize) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3SetContinuousStates", "a co-simulation FMU only")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                c: Fmi3Instance,
                _x: *mut f64,
                _n: usize,
            ) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3GetContinuousStateDerivatives", "a co-simulation FMU only")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetEventIndicators(c: Fmi3Instance, _x: *mut f64, _n: usize) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3GetEventIndicators", "a co-simulation FMU only")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStates(c: Fmi3Instance, _x: *mut f64, _n: usize) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3GetContinuousStates", "a co-simulation FMU only")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                c: Fmi3Instance,
                _x: *mut f64,
                _n: usize,
            ) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3GetNominalsOfContinuousStates", "a co-simulation FMU only")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(c: Fmi3Instance, _n: *mut usize) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3GetNumberOfEventIndicators", "a co-simulation FMU only")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(c: Fmi3Instance, _n: *mut usize) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3GetNumberOfContinuousStates", "a co-simulation FMU only")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(c: Fmi3Instance, _clock: u32, _t: f64) -> Fmi2Status {
                api3::unsupported::<M>(c, "fmi3ActivateModelPartition", "a co-simulation FMU only")
            }
        }
    };
}
