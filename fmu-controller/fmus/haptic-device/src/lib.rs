//! `HapticDevice.fmu`: the operator's Phantom Omni of the paper's Sections 4.4 and 5 (Eq. 45-46),
//! the component [`fmu_controller::haptic_device::HapticDeviceFmu`] exported as an FMI 2.0
//! Co-Simulation FMU.
fmi_export::export_fmu!(fmu_controller::haptic_device::HapticDeviceFmu);
