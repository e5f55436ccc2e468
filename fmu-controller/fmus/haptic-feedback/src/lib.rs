//! `HapticFeedback.fmu`: the block of Eq. 47 (the paper's Fig. 5),
//! [`fmu_controller::blocks::haptic_feedback`] exported as an FMI 2.0 Co-Simulation FMU.
fmi_export::export_fmu!(fmu_controller::blocks::haptic_feedback::HapticFeedbackFmu);
