//! The cdylib built from `export_fmu!` exports exactly the 34 FMI 2.0 functions of
//! `fmu_core::ffi::exported_function_names()` and the 75 FMI 3.0 functions of
//! `fmu_core::ffi3::exported_function_names()` (every typedef of `fmi3FunctionTypes.h`), and
//! each one resolves and can be called through the header's typedef.
//!
//! The signatures themselves are already checked at compile time (the crate builds against the
//! `fmi-sys` typedefs); this test checks the symbol table of the built library: nothing missing,
//! nothing extra with the `fmi2` prefix, nothing mangled.

use std::collections::BTreeSet;
use std::ffi::CStr;
use std::path::PathBuf;

/// The cdylib Cargo built with this test: `target/<profile>/deps/libabi_check.so`, next to this
/// test binary (`cargo build` also copies it to `target/<profile>/`).
fn library_path() -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    let deps = exe.parent().expect("target/<profile>/deps");
    let file = format!(
        "{}abi_check{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    );
    let candidates = [deps.join(&file), deps.parent().unwrap_or(deps).join(&file)];
    candidates
        .iter()
        .find(|p| p.is_file())
        .unwrap_or_else(|| panic!("the cdylib is not built: none of {candidates:?}"))
        .clone()
}

/// Names of the defined, global or weak, function symbols in an ELF64 little-endian shared
/// library's dynamic symbol table (what `dlsym` can find). A minimal reader: every offset is
/// bounds-checked and a malformed file fails the test, not the process.
fn elf_exported_functions(bytes: &[u8]) -> BTreeSet<String> {
    let u16_at = |o: usize| u16::from_le_bytes(bytes[o..o + 2].try_into().unwrap()) as usize;
    let u32_at = |o: usize| u32::from_le_bytes(bytes[o..o + 4].try_into().unwrap()) as usize;
    let u64_at = |o: usize| u64::from_le_bytes(bytes[o..o + 8].try_into().unwrap()) as usize;
    assert_eq!(&bytes[..4], b"\x7fELF", "not an ELF file");
    assert_eq!(bytes[4], 2, "not ELF64");
    assert_eq!(bytes[5], 1, "not little-endian");
    let (shoff, shentsize, shnum) = (u64_at(0x28), u16_at(0x3a), u16_at(0x3c));
    let section = |i: usize| {
        let o = shoff + i * shentsize;
        // (type, offset, size, link, entsize)
        (
            u32_at(o + 4),
            u64_at(o + 0x18),
            u64_at(o + 0x20),
            u32_at(o + 0x28),
            u64_at(o + 0x38),
        )
    };
    const SHT_DYNSYM: usize = 11;
    const STT_FUNC: u8 = 2;
    const STB_GLOBAL: u8 = 1;
    const STB_WEAK: u8 = 2;
    let dynsym = (0..shnum)
        .map(section)
        .find(|s| s.0 == SHT_DYNSYM)
        .expect("no .dynsym");
    let (_, off, size, link, entsize) = dynsym;
    let (_, str_off, str_size, _, _) = section(link);
    let strtab = &bytes[str_off..str_off + str_size];
    let mut names = BTreeSet::new();
    for k in 0..size / entsize {
        let s = off + k * entsize;
        let (name, info, shndx) = (u32_at(s), bytes[s + 4], u16_at(s + 6));
        let (bind, kind) = (info >> 4, info & 0xf);
        if shndx == 0 || kind != STT_FUNC || !(bind == STB_GLOBAL || bind == STB_WEAK) {
            continue; // undefined (imported), not a function, or local
        }
        let name = CStr::from_bytes_until_nul(&strtab[name..]).expect("unterminated name");
        names.insert(name.to_string_lossy().into_owned());
    }
    names
}

#[test]
fn the_table_has_34_distinct_functions() {
    let names = fmu_core::ffi::exported_function_names();
    assert_eq!(names.len(), 34);
    assert_eq!(
        names.iter().collect::<BTreeSet<_>>().len(),
        34,
        "duplicates in {names:?}"
    );
    assert!(names.iter().all(|n| n.starts_with("fmi2")));
    assert_eq!(abi_check::FMI2_EXPORTED_FUNCTIONS, 34);
}

/// `fmi3FunctionTypes.h` of FMI 3.0 declares 75 function typedefs; the table has each once
/// (the compile-time check proves each listed one has the header's signature).
#[test]
fn the_fmi3_table_has_75_distinct_functions() {
    let names = fmu_core::ffi3::exported_function_names();
    assert_eq!(names.len(), 75);
    assert_eq!(
        names.iter().collect::<BTreeSet<_>>().len(),
        75,
        "duplicates in {names:?}"
    );
    assert!(names.iter().all(|n| n.starts_with("fmi3")));
    assert_eq!(abi_check::FMI3_EXPORTED_FUNCTIONS, 75);
}

#[cfg(all(
    target_os = "linux",
    target_pointer_width = "64",
    target_endian = "little"
))]
#[test]
fn the_library_exports_exactly_the_table() {
    let bytes = std::fs::read(library_path()).unwrap();
    let exported = elf_exported_functions(&bytes);
    let fmi: BTreeSet<String> = exported
        .iter()
        .filter(|n| n.starts_with("fmi2"))
        .cloned()
        .collect();
    let expected: BTreeSet<String> = fmu_core::ffi::exported_function_names()
        .into_iter()
        .map(String::from)
        .collect();
    assert_eq!(
        fmi,
        expected,
        "missing: {:?}, extra: {:?}",
        expected.difference(&fmi),
        fmi.difference(&expected)
    );
    assert_eq!(fmi.len(), 34);
    let fmi3: BTreeSet<String> = exported
        .iter()
        .filter(|n| n.starts_with("fmi3"))
        .cloned()
        .collect();
    let expected3: BTreeSet<String> = fmu_core::ffi3::exported_function_names()
        .into_iter()
        .map(String::from)
        .collect();
    assert_eq!(
        fmi3,
        expected3,
        "missing: {:?}, extra: {:?}",
        expected3.difference(&fmi3),
        fmi3.difference(&expected3)
    );
    // The only other export is fmi-sys's `callback_log` (from its logger.c), the reason why
    // fmi-sys is confined to this crate and never reaches a shipped library.
    let others: Vec<&String> = exported
        .iter()
        .filter(|n| !n.starts_with("fmi2") && !n.starts_with("fmi3"))
        .collect();
    assert!(
        others.iter().all(|n| *n == "callback_log"),
        "unexpected exports: {others:?}"
    );
}

/// Messages `fmi-sys`'s `callback_log` hands to the `log` crate: (target = instance, message).
static LOG: std::sync::Mutex<Vec<(String, String)>> = std::sync::Mutex::new(Vec::new());

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata<'_>) -> bool {
        true
    }
    fn log(&self, record: &log::Record<'_>) {
        let entry = (record.target().to_owned(), record.args().to_string());
        LOG.lock().unwrap_or_else(|e| e.into_inner()).push(entry);
    }
    fn flush(&self) {}
}

/// Looks up `name` as the header's `fmi2<Name>TYPE` (an `Option` of the function pointer,
/// pointer-sized with NULL as `None`) and unwraps it.
///
/// # Safety
/// The symbol must have that type (the crate's compile-time check says it has).
unsafe fn sym<F: Copy + Unwrap>(lib: &libloading::Library, name: &[u8]) -> F::Fn {
    // SAFETY: forwarded to the caller.
    let f: F = unsafe { *lib.get::<F>(name).unwrap() };
    f.unwrap_fn()
        .unwrap_or_else(|| panic!("{} is NULL", String::from_utf8_lossy(name)))
}

/// `Option<fn>` -> `fn`, for the header's typedefs.
trait Unwrap {
    type Fn;
    fn unwrap_fn(self) -> Option<Self::Fn>;
}

impl<T> Unwrap for Option<T> {
    type Fn = T;
    fn unwrap_fn(self) -> Option<T> {
        self
    }
}

/// Every name resolves with `dlsym`, and a few calls through the header's typedefs work, with
/// fmi-sys's variadic C logger as the host's logger.
#[test]
fn the_functions_resolve_and_answer() {
    use fmu_core::ffi::*;
    log::set_logger(&Capture).unwrap();
    log::set_max_level(log::LevelFilter::Trace);
    // SAFETY: loading our own cdylib, whose initialisers are Rust's (none of our own).
    let lib = unsafe { libloading::Library::new(library_path()) }.unwrap();
    for name in fmu_core::ffi::exported_function_names() {
        // SAFETY: only the address is looked up; it is not called through this type.
        let sym = unsafe { lib.get::<*const ()>(name.as_bytes()) };
        assert!(sym.is_ok(), "{name} does not resolve");
    }
    // SAFETY: the symbols have the header's types (checked at compile time by the crate).
    unsafe {
        let version = lib
            .get::<unsafe extern "C" fn() -> *const fmi2Char>(b"fmi2GetVersion")
            .unwrap();
        assert_eq!(CStr::from_ptr(version()).to_str().unwrap(), "2.0");
        let platform = lib
            .get::<unsafe extern "C" fn() -> *const fmi2Char>(b"fmi2GetTypesPlatform")
            .unwrap();
        assert_eq!(CStr::from_ptr(platform()).to_str().unwrap(), "default");
        let instantiate = sym::<fmi2InstantiateTYPE>(&lib, b"fmi2Instantiate");
        let free = sym::<fmi2FreeInstanceTYPE>(&lib, b"fmi2FreeInstance");
        let do_step = sym::<fmi2DoStepTYPE>(&lib, b"fmi2DoStep");
        let setup = sym::<fmi2SetupExperimentTYPE>(&lib, b"fmi2SetupExperiment");
        let enter = sym::<fmi2EnterInitializationModeTYPE>(&lib, b"fmi2EnterInitializationMode");
        let exit = sym::<fmi2ExitInitializationModeTYPE>(&lib, b"fmi2ExitInitializationMode");
        let set_real = sym::<fmi2SetRealTYPE>(&lib, b"fmi2SetReal");
        let get_real = sym::<fmi2GetRealTYPE>(&lib, b"fmi2GetReal");

        // fmi-sys's C logger (logger.c): variadic as in the header, it formats the message with
        // vsnprintf like a real host and hands the result to `callback_log` (the `log` crate).
        extern "C" {
            fn callback_logger_handler(
                env: fmi2ComponentEnvironment,
                name: fmi2String,
                status: fmi2Status,
                category: fmi2String,
                message: fmi2String,
                ...
            );
        }
        let callbacks = fmi2CallbackFunctions {
            logger: Some(callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let guid =
            std::ffi::CString::new(fmu_core::describe::model_guid::<abi_check::Gain>()).unwrap();
        let c = instantiate(
            c"abi".as_ptr(),
            1,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(setup(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(enter(c), 0);
        assert_eq!(set_real(c, [0u32].as_ptr(), 1, [1.5f64].as_ptr()), 0);
        assert_eq!(exit(c), 0);
        assert_eq!(do_step(c, 0.0, 0.1, 1), 0);
        let mut y = [0.0f64];
        assert_eq!(get_real(c, [2u32].as_ptr(), 1, y.as_mut_ptr()), 0);
        assert_eq!(y[0], 3.0);
        // Errors go through printf-style formatting: the layer doubles '%', so a message with
        // "%s" and "%n" in it comes out verbatim instead of reading (or writing!) varargs.
        let set_debug_logging = sym::<fmi2SetDebugLoggingTYPE>(&lib, b"fmi2SetDebugLogging");
        let category = c"log%s%n%d".as_ptr();
        assert_eq!(set_debug_logging(c, 1, 1, &category), 3);
        assert_eq!(do_step(c, 5.0, 0.1, 1), 3);
        free(c);
        let seen = LOG.lock().unwrap().clone();
        assert!(
            seen.iter().any(
                |(target, m)| target == "abi" && m.contains("unknown log category 'log%s%n%d'")
            ),
            "{seen:?}"
        );
        assert!(
            seen.iter()
                .any(|(_, m)| m.contains("fmi2DoStep") && m.contains("communication point")),
            "{seen:?}"
        );
    }
}

/// The FMI 3.0 functions resolve and answer through the header's typedefs: a short run of the
/// gain, with a non-variadic FMI 3.0 logger.
#[test]
fn the_fmi3_functions_resolve_and_answer() {
    use fmu_core::ffi3::*;
    // SAFETY: loading our own cdylib, whose initialisers are Rust's (none of our own).
    let lib = unsafe { libloading::Library::new(library_path()) }.unwrap();
    for name in fmu_core::ffi3::exported_function_names() {
        // SAFETY: only the address is looked up; it is not called through this type.
        let sym = unsafe { lib.get::<*const ()>(name.as_bytes()) };
        assert!(sym.is_ok(), "{name} does not resolve");
    }
    static SEEN: std::sync::Mutex<Vec<String>> = std::sync::Mutex::new(Vec::new());
    unsafe extern "C" fn logger(
        _env: fmi3InstanceEnvironment,
        _status: fmi3Status,
        _category: fmi3String,
        message: fmi3String,
    ) {
        // SAFETY: the layer passes a valid C string.
        let text = unsafe { CStr::from_ptr(message) }
            .to_string_lossy()
            .into_owned();
        SEEN.lock().unwrap().push(text);
    }
    // SAFETY: the symbols have the header's types (checked at compile time by the crate).
    unsafe {
        let version = sym::<fmi3GetVersionTYPE>(&lib, b"fmi3GetVersion");
        assert_eq!(CStr::from_ptr(version()).to_str().unwrap(), "3.0");
        let instantiate =
            sym::<fmi3InstantiateCoSimulationTYPE>(&lib, b"fmi3InstantiateCoSimulation");
        let free = sym::<fmi3FreeInstanceTYPE>(&lib, b"fmi3FreeInstance");
        let enter = sym::<fmi3EnterInitializationModeTYPE>(&lib, b"fmi3EnterInitializationMode");
        let exit = sym::<fmi3ExitInitializationModeTYPE>(&lib, b"fmi3ExitInitializationMode");
        let set = sym::<fmi3SetFloat64TYPE>(&lib, b"fmi3SetFloat64");
        let get = sym::<fmi3GetFloat64TYPE>(&lib, b"fmi3GetFloat64");
        let do_step = sym::<fmi3DoStepTYPE>(&lib, b"fmi3DoStep");
        let event = sym::<fmi3EnterEventModeTYPE>(&lib, b"fmi3EnterEventMode");
        let token =
            std::ffi::CString::new(fmu_core::describe::model_guid::<abi_check::Gain>()).unwrap();
        let c = instantiate(
            c"abi3".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            Some(logger),
            None,
        );
        assert!(!c.is_null());
        assert_eq!(enter(c, false, 0.0, 0.0, false, 0.0), 0);
        assert_eq!(set(c, [0u32].as_ptr(), 1, [1.5f64].as_ptr(), 1), 0);
        assert_eq!(exit(c), 0);
        let (mut ev, mut term, mut early, mut last) = (true, true, true, -1.0);
        assert_eq!(
            do_step(c, 0.0, 0.1, true, &mut ev, &mut term, &mut early, &mut last),
            0
        );
        assert_eq!((ev, term, early, last), (false, false, false, 0.1));
        let mut y = [0.0f64; 2];
        // y, and time (one past the last declared variable).
        assert_eq!(get(c, [2u32, 3].as_ptr(), 2, y.as_mut_ptr(), 2), 0);
        assert_eq!(y, [3.0, 0.1]);
        assert_eq!(event(c), 3);
        free(c);
        let seen = SEEN.lock().unwrap().clone();
        assert!(
            seen.iter()
                .any(|m| m.contains("fmi3EnterEventMode") && m.contains("not supported")),
            "{seen:?}"
        );
    }
}
