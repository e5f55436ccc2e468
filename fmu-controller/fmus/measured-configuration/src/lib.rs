//! `MeasuredConfiguration.fmu`: the block of Eq. 1, 21 (the paper's Fig. 5),
//! [`fmu_controller::blocks::anchor_references`] exported as an FMI 2.0 Co-Simulation FMU.
fmi_export::export_fmu!(fmu_controller::blocks::measured_configuration::MeasuredConfigurationFmu);
