//! Loading real third-party (pythonfmu) FMUs into the Rust process and driving them through the FMI API.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod common;

use co_sim_master::{Fmu, LoadOptions};

use acts_test_support::thirdparty;
use co_sim_master::archive::{self, Limits};
use co_sim_master::fmi2::{Instance, Library};
use common::{c_fmu, c_fmu_description, write_zip, CFmu};
use std::path::Path;

fn assert_send<T: Send>() {}

#[test]
fn instance_handle_is_send() {
    assert_send::<Instance>();
    assert_send::<co_sim_master::fmi2::FmuState>();
}

/// Runs `cosim validate` on `fmu` with TMPDIR inside `root`: (exit code, stderr).
fn refused(root: &Path, fmu: &Path) -> (i32, String) {
    let tmp = root.join("tmp");
    std::fs::create_dir_all(&tmp).unwrap();
    let out = common::cosim(false)
        .env("TMPDIR", &tmp)
        .arg("validate")
        .arg(fmu)
        .output()
        .unwrap();
    // The private extraction directory is gone, and nothing else was created next to it.
    assert_eq!(
        std::fs::read_dir(&tmp).unwrap().count(),
        0,
        "extraction directory left behind"
    );
    (
        out.status.code().unwrap(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn md() -> String {
    c_fmu_description("Evil", &CFmu::default())
}

#[test]
fn zip_slip_is_refused_and_nothing_lands_outside() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = dir.path().join("slip.fmu");
    write_zip(
        &fmu,
        &[
            ("modelDescription.xml", md().as_bytes()),
            ("../evil.txt", b"pwned"),
        ],
    );
    let (code, stderr) = refused(dir.path(), &fmu);
    assert_eq!(code, 3, "{stderr}");
    assert!(
        stderr.contains("\"../evil.txt\" refused") && stderr.contains("'..'"),
        "{stderr}"
    );
    assert!(!dir.path().join("evil.txt").exists());
}

#[test]
fn absolute_path_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("abs-evil.txt");
    let fmu = dir.path().join("abs.fmu");
    let name = target.to_str().unwrap().to_owned();
    write_zip(
        &fmu,
        &[("modelDescription.xml", md().as_bytes()), (&name, b"pwned")],
    );
    let (code, stderr) = refused(dir.path(), &fmu);
    assert_eq!(code, 3, "{stderr}");
    assert!(
        stderr.contains("absolute path") && stderr.contains(&name),
        "{stderr}"
    );
    assert!(!target.exists());
}

#[test]
fn symlink_is_refused() {
    use std::io::Write;
    let dir = tempfile::tempdir().unwrap();
    let fmu = dir.path().join("link.fmu");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let opts = zip::write::SimpleFileOptions::default();
    zip.start_file("modelDescription.xml", opts).unwrap();
    zip.write_all(md().as_bytes()).unwrap();
    zip.add_symlink("resources/passwd", "/etc/passwd", opts)
        .unwrap();
    zip.finish().unwrap();
    let (code, stderr) = refused(dir.path(), &fmu);
    assert_eq!(code, 3, "{stderr}");
    assert!(
        stderr.contains("\"resources/passwd\" refused: symbolic links"),
        "{stderr}"
    );
}

#[test]
fn missing_binary_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = dir.path().join("nobin.fmu");
    write_zip(&fmu, &[("modelDescription.xml", md().as_bytes())]);
    let err = co_sim_master::Fmu::load(&fmu, &Default::default())
        .err()
        .expect("must be refused");
    assert!(
        err.to_string()
            .contains("missing binary binaries/linux64/cosim_test_fmu.so"),
        "{err}"
    );
}

#[test]
fn broken_xml_is_refused_with_its_line() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = dir.path().join("broken.fmu");
    let xml = "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"2.0\" modelName=\"x\" guid=\"g\">\n  <ModelVariables>\n</fmiModelDescription>\n";
    write_zip(&fmu, &[("modelDescription.xml", xml.as_bytes())]);
    let (code, stderr) = refused(dir.path(), &fmu);
    assert_eq!(code, 3, "{stderr}");
    assert!(
        stderr.contains("modelDescription.xml") && stderr.contains("line"),
        "{stderr}"
    );
}

#[test]
fn not_a_zip_is_malformed() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = dir.path().join("junk.fmu");
    std::fs::write(&fmu, b"this is not a zip archive").unwrap();
    let (code, stderr) = refused(dir.path(), &fmu);
    assert_eq!(code, 3, "{stderr}");
    assert!(stderr.contains("not a readable zip archive"), "{stderr}");
}

#[test]
fn oversized_entries_and_totals_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = dir.path().join("big.fmu");
    let big = vec![b'x'; 4096];
    write_zip(&fmu, &[("a.bin", &big), ("b.bin", &big)]);
    let per_entry = Limits {
        max_entry_bytes: 1000,
        ..Limits::default()
    };
    let e = archive::unpack(&fmu, &per_entry).err().unwrap().to_string();
    assert!(
        e.contains("\"a.bin\" refused: larger than the limit"),
        "{e}"
    );
    let total = Limits {
        max_total_bytes: 6000,
        ..Limits::default()
    };
    let e = archive::unpack(&fmu, &total).err().unwrap().to_string();
    assert!(e.contains("\"b.bin\" refused"), "{e}");
    assert!(archive::unpack(&fmu, &Limits::default()).is_ok());
}

#[test]
fn every_missing_fmi_function_is_listed() {
    // libm is a shared library but no FMU: all mandatory functions are missing, in one error.
    let err = Library::open(Path::new("libm.so.6"), true)
        .err()
        .expect("not an FMU")
        .to_string();
    for f in [
        "fmi2Instantiate",
        "fmi2DoStep",
        "fmi2GetReal",
        "fmi2GetStringStatus",
        "fmi2GetFMUstate",
        "fmi2CancelStep",
    ] {
        assert!(err.contains(f), "{f} not listed: {err}");
    }
    // The state functions are mandatory only for FMUs that declare canGetAndSetFMUstate.
    let err = Library::open(Path::new("libm.so.6"), false)
        .err()
        .unwrap()
        .to_string();
    assert!(!err.contains("fmi2GetFMUstate"), "{err}");
}

#[test]
fn once_per_process_is_honoured() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = c_fmu(
        dir.path(),
        "Once",
        &CFmu {
            once_per_process: true,
            ..CFmu::default()
        },
    );
    let fmu = co_sim_master::Fmu::load(&fmu, &Default::default()).unwrap();
    let first = fmu.instantiate("a", false).unwrap();
    let e = fmu
        .instantiate("b", false)
        .err()
        .expect("second instance refused")
        .to_string();
    assert!(e.contains("canBeInstantiatedOnlyOncePerProcess"), "{e}");
    drop(first);
    assert!(
        fmu.instantiate("c", false).is_ok(),
        "free releases the slot"
    );
}

#[test]
fn fmu_state_get_set_free() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = co_sim_master::Fmu::load(
        &c_fmu(dir.path(), "State", &CFmu::default()),
        &Default::default(),
    )
    .unwrap();
    let mut i = fmu.instantiate("s", false).unwrap();
    i.set_integer(&[0], &[1]).unwrap(); // mode 1: y = time
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i.do_step(0.0, 0.2, false).unwrap();
    let saved = i.get_state(None).unwrap();
    i.do_step(0.2, 0.3, false).unwrap();
    let mut y = [0.0];
    i.get_real(&[1], &mut y).unwrap();
    assert_eq!(y[0], 0.5);
    i.set_state(&saved).unwrap();
    i.get_real(&[1], &mut y).unwrap();
    assert_eq!(y[0], 0.2);
    let saved = i.get_state(Some(saved)).unwrap(); // overwritten in place
    i.free_state(saved).unwrap();
}

/// Both pythonfmu FMUs are instantiated before either is driven and freed together at the end (see
/// `acts_test_support::thirdparty` for why).
#[test]
fn pythonfmu_fmus_run_in_a_rust_process() {
    thirdparty::preload_python();
    let spring = Fmu::load(&thirdparty::fmu("SpringMass"), &LoadOptions::default()).unwrap();
    let types = Fmu::load(&thirdparty::fmu("Types"), &LoadOptions::default()).unwrap();
    let mut mass = spring.instantiate("m1", true).unwrap();
    let mut t = types.instantiate("types", false).unwrap();
    spring_mass_oscillates(&spring, &mut mass);
    integer_boolean_string_through_the_api(&types, &mut t);
}

fn spring_mass_oscillates(fmu: &Fmu, inst: &mut Instance) {
    let vr = |n: &str| fmu.description.variable_by_name(n).unwrap().value_reference;
    inst.setup_experiment(None, 0.0, Some(1.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_real(&[vr("x_other")], &[0.0]).unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut t = 0.0;
    for _ in 0..10 {
        inst.do_step(t, 0.01, true).unwrap();
        t += 0.01;
    }
    let mut x = [0.0; 2];
    inst.get_real(&[vr("x"), vr("v")], &mut x).unwrap();
    // m x'' = -k x with x(0) = 1, k = 4, m = 1: x = cos(2 t)
    assert!((x[0] - (2.0f64 * 0.1).cos()).abs() < 1e-3, "{x:?}");
    inst.terminate().unwrap();
}

fn integer_boolean_string_through_the_api(fmu: &Fmu, i: &mut Instance) {
    let md = &fmu.description;
    let vr = |n: &str| md.variable_by_name(n).unwrap().value_reference;
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.set_integer(&[vr("i_in")], &[20]).unwrap();
    i.set_boolean(&[vr("b_in")], &[true]).unwrap();
    i.set_string(&[vr("s_in")], &["héllo"]).unwrap();
    i.exit_initialization_mode().unwrap();
    i.do_step(0.0, 0.5, true).unwrap();
    i.do_step(0.5, 0.5, true).unwrap();
    let mut ints = [0; 2];
    i.get_integer(&[vr("count"), vr("i_out")], &mut ints)
        .unwrap();
    assert_eq!(ints, [2, 42]);
    let mut b = [true];
    i.get_boolean(&[vr("b_out")], &mut b).unwrap();
    assert_eq!(b, [false]);
    let (_, s) = i.get_string(&[vr("s_out")]).unwrap();
    assert_eq!(s, vec!["héllo!!".to_owned()]);
}
