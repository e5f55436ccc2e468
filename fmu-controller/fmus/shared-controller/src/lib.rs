//! `SharedController.fmu`: the shared controller of the paper's Fig. 3, the component
//! [`fmu_controller::shared::SharedControllerFmu`] exported as an FMI 2.0 Co-Simulation FMU.
//! The number of quadrotors is fixed at build time by `ACTS_QUADROTORS` (default 8).
fmi_export::export_fmu!(fmu_controller::shared::SharedControllerFmu);
