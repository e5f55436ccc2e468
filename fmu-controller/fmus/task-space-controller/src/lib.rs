//! `TaskSpaceController.fmu`: the block of Eq. 35 (the paper's Fig. 5),
//! [`fmu_controller::blocks::task_space_controller`] exported as an FMI 2.0 Co-Simulation FMU.
fmi_export::export_fmu!(fmu_controller::blocks::task_space_controller::TaskSpaceControllerFmu);
