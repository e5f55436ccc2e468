fmi_export::export_fmu!(fmu_plant::CablePlantFmu);
