//! `InputShaper.fmu`: the input shaper of the paper's Appendix A (Eq. 48 and 49), the component
//! [`fmu_controller::input_shaper::InputShaperFmu`] exported as an FMI 2.0 Co-Simulation FMU.
fmi_export::export_fmu!(fmu_controller::input_shaper::InputShaperFmu);
