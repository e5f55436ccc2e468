//! A loaded FMU: unpacked archive, parsed and validated description, resolved binary.

use crate::archive::{self, ArchiveError, Limits, Unpacked};
use crate::fmi2::{python, CallError, Instance, InstantiateArgs, Library, LibraryError};
use model_description::{ModelDescription, Problem};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// How strictly to load.
#[derive(Clone, Copy, Debug, Default)]
pub struct LoadOptions {
    /// Validation problems are fatal instead of warnings.
    pub strict: bool,
    pub limits: Limits,
}

#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    #[error(transparent)]
    Archive(#[from] ArchiveError),
    #[error("{fmu}: cannot read modelDescription.xml: {message}")]
    NoDescription { fmu: PathBuf, message: String },
    #[error("{fmu}: modelDescription.xml: {error}")]
    BadDescription {
        fmu: PathBuf,
        error: model_description::ReadError,
    },
    #[error("{fmu}: modelDescription.xml has {} problem(s) (--strict):\n  {}", problems.len(),
        problems.iter().map(|p| p.message.as_str()).collect::<Vec<_>>().join("\n  "))]
    Invalid {
        fmu: PathBuf,
        problems: Vec<Problem>,
    },
    #[error("{fmu}: not a Co-Simulation FMU (no <CoSimulation> element)")]
    NotCoSimulation { fmu: PathBuf },
    #[error("{fmu}: fmiVersion is {version:?}, this master runs FMI 2.0")]
    WrongVersion { fmu: PathBuf, version: String },
    #[error("{fmu}: missing binary {binary}")]
    MissingBinary { fmu: PathBuf, binary: String },
    #[error("{fmu}: {error}")]
    Library { fmu: PathBuf, error: LibraryError },
}

/// An FMU ready to instantiate. Instances share its binary; the unpacked files live as long as it does.
pub struct Fmu {
    pub path: PathBuf,
    pub description: ModelDescription,
    /// What the validator found (fatal under `strict`, so then always empty).
    pub problems: Vec<Problem>,
    library: Arc<Library>,
    unpacked: Unpacked,
}

/// Loads an FMU binary; one that fails for want of the Python C API (a pythonfmu FMU) is loaded
/// again after libpython has been found and preloaded ([`crate::fmi2::python`]).
fn open_library(so: &Path, needs_state: bool) -> Result<Library, LibraryError> {
    match Library::open(so, needs_state) {
        Err(LibraryError::Open { path, message }) if python::needs_python(&message) => {
            let lib = python::find_libpython().map_err(|why| LibraryError::Open {
                path: path.clone(),
                message: format!(
                    "{message}: a pythonfmu FMU, it needs libpython loaded first, and none was found ({why}); \
                     pass --preload /path/to/libpython3.X.so.1.0, or set COSIM_LIBPYTHON or COSIM_PYTHON"
                ),
            })?;
            log::info!(
                "{}: needs the Python C API (pythonfmu); preloading {}",
                so.display(),
                lib.display()
            );
            crate::fmi2::preload_global(&lib)?;
            Library::open(so, needs_state)
        }
        other => other,
    }
}

/// Reads and parses `modelDescription.xml` of an unpacked FMU.
pub fn read_description(fmu: &Path, dir: &Path) -> Result<ModelDescription, LoadError> {
    let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).map_err(|e| {
        LoadError::NoDescription {
            fmu: fmu.to_path_buf(),
            message: e.to_string(),
        }
    })?;
    model_description::from_str(&xml).map_err(|error| LoadError::BadDescription {
        fmu: fmu.to_path_buf(),
        error,
    })
}

/// Unpacks and parses an FMU without loading its binary (for `cosim info`/`validate`).
pub fn inspect(
    path: &Path,
    limits: &Limits,
) -> Result<(ModelDescription, Vec<Problem>, Unpacked), LoadError> {
    let unpacked = archive::unpack(path, limits)?;
    let description = read_description(path, unpacked.path())?;
    let problems = model_description::validate(&description);
    Ok((description, problems, unpacked))
}

impl Fmu {
    pub fn load(path: &Path, options: &LoadOptions) -> Result<Fmu, LoadError> {
        let (description, problems, unpacked) = inspect(path, &options.limits)?;
        if options.strict && !problems.is_empty() {
            return Err(LoadError::Invalid {
                fmu: path.to_path_buf(),
                problems,
            });
        }
        for p in &problems {
            log::warn!("{}: {}", path.display(), p.message);
        }
        if !description.fmi_version.starts_with("2.") {
            return Err(LoadError::WrongVersion {
                fmu: path.to_path_buf(),
                version: description.fmi_version.clone(),
            });
        }
        let cs = description
            .co_simulation
            .as_ref()
            .ok_or_else(|| LoadError::NotCoSimulation {
                fmu: path.to_path_buf(),
            })?;
        let binary = format!("binaries/linux64/{}.so", cs.common.model_identifier);
        let so = unpacked.path().join(&binary);
        if !so.is_file() {
            return Err(LoadError::MissingBinary {
                fmu: path.to_path_buf(),
                binary,
            });
        }
        let needs_state = cs.common.can_get_and_set_fmu_state.unwrap_or(false);
        let library = open_library(&so, needs_state).map_err(|error| LoadError::Library {
            fmu: path.to_path_buf(),
            error,
        })?;
        Ok(Fmu {
            path: path.to_path_buf(),
            description,
            problems,
            library: Arc::new(library),
            unpacked,
        })
    }

    /// The unpacked archive's root directory.
    pub fn directory(&self) -> &Path {
        self.unpacked.path()
    }

    /// `file:///.../resources`, percent-encoded (what fmpy passes too).
    pub fn resource_uri(&self) -> String {
        crate::uri::file_uri(&self.unpacked.path().join("resources"))
    }

    pub fn can_get_and_set_state(&self) -> bool {
        self.description
            .co_simulation
            .as_ref()
            .and_then(|cs| cs.common.can_get_and_set_fmu_state)
            .unwrap_or(false)
    }

    pub fn library(&self) -> &Arc<Library> {
        &self.library
    }

    pub fn instantiate(
        &self,
        instance_name: &str,
        logging_on: bool,
    ) -> Result<Instance, CallError> {
        let once = self
            .description
            .co_simulation
            .as_ref()
            .and_then(|cs| cs.common.can_be_instantiated_only_once_per_process)
            .unwrap_or(false);
        Instance::new(
            Arc::clone(&self.library),
            &InstantiateArgs {
                instance_name,
                guid: &self.description.guid,
                resource_uri: &self.resource_uri(),
                visible: false,
                logging_on,
                only_once_per_process: once,
            },
        )
    }
}
