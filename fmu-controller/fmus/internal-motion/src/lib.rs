//! `InternalMotion.fmu`: the block of Eq. 29-30 (the paper's Fig. 5),
//! [`fmu_controller::blocks::anchor_references`] exported as an FMI 2.0 Co-Simulation FMU.
fmi_export::export_fmu!(fmu_controller::blocks::internal_motion::InternalMotionFmu);
