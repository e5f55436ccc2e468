//! `QuadrotorController.fmu`: the block of Eq. 43-44 (the paper's Fig. 5),
//! [`fmu_controller::blocks::quadrotor_controller`] exported as an FMI 2.0 Co-Simulation FMU.
fmi_export::export_fmu!(fmu_controller::blocks::quadrotor_controller::QuadrotorControllerFmu);
