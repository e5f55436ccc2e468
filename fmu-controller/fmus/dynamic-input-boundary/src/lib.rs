//! `DynamicInputBoundary.fmu`: the block of Eq. 31-34 (the paper's Fig. 5),
//! [`fmu_controller::blocks::dynamic_input_boundary`] exported as an FMI 2.0 Co-Simulation FMU.
fmi_export::export_fmu!(fmu_controller::blocks::dynamic_input_boundary::DynamicInputBoundaryFmu);
