//! `PassivityLayer.fmu`: passive set-position modulation (the paper's Section 4.4, ref. [27])
//! between the controller's Eq. 47 command and the haptic device, the component
//! [`fmu_controller::passivity::PassivityLayerFmu`] exported as an FMI 2.0 Co-Simulation FMU.
fmi_export::export_fmu!(fmu_controller::passivity::PassivityLayerFmu);
