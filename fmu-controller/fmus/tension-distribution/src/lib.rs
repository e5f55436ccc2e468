//! `TensionDistribution.fmu`: the tension distribution of the paper's Section 4.3.1 and Appendix B
//! (Eq. 38-42, 50-56), the component [`fmu_controller::tension::TensionDistributionFmu`] exported as
//! an FMI 2.0 Co-Simulation FMU.
fmi_export::export_fmu!(fmu_controller::tension::TensionDistributionFmu);
