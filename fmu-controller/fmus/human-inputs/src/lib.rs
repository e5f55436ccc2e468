//! `HumanInputs.fmu`: the block of Sec. 4.1.1 (the paper's Fig. 5),
//! [`fmu_controller::blocks::anchor_references`] exported as an FMI 2.0 Co-Simulation FMU.
fmi_export::export_fmu!(fmu_controller::blocks::human_inputs::HumanInputsFmu);
