//! `Operator.fmu`: a modelled person in the loop of the paper's Section 5 (hand impedance on the
//! haptic device's stylus, an intention from the world's task, reactions to the force feedback),
//! the component [`fmu_controller::operator::OperatorFmu`] exported as an FMI 2.0 Co-Simulation FMU.
fmi_export::export_fmu!(fmu_controller::operator::OperatorFmu);
