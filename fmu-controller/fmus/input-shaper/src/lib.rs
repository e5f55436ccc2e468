// fmi_export::export_fmu!(fmu_controller::input_shaper::InputShaperFmu);
