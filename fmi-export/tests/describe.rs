//! modelDescription.xml as the export layer writes it from a table: header provenance, the
//! dimensionless-unit rule, index families and the shared-parameter annotation, validated by the
//! project's validator (the rules fmpy and FMI Library apply).
#![allow(clippy::unwrap_used, clippy::indexing_slicing)]

use fmi_export::table::{indexed, Table, NO_INPUTS};
use fmi_export::{place, Context, Model, ModelInfo, StepOutcome, Variable};

struct Pendulums {
    world: String,
    /// Lengths (m) of 2 pendulums, 3 segments each.
    lengths: Vec<[f64; 3]>,
    ratio: f64,
    angle: Vec<f64>,
}

impl Model for Pendulums {
    fn info() -> ModelInfo {
        ModelInfo {
            default_stop_time: 1.0,
            ..fmi_export::model_info!("Pendulums", "test model", 0.1)
        }
    }

    fn variables() -> Vec<Variable<Self>> {
        let mut t = Table::<Self>::new();
        t.fixed(
            "world",
            "",
            "the world both peers simulate",
            place!(s.world),
        )
        .shared_with_peers();
        for i in 0..2 {
            for k in 0..3 {
                let name = indexed("pendulum[#].length[#]", &[i, k]);
                t.fixed(name, "m", "segment length", place!(s.lengths[i][k]))
                    .min(0.0);
            }
        }
        t.tunable("ratio", "1", "a dimensionless gain", place!(s.ratio));
        for i in 0..2 {
            let name = indexed("pendulum[#].angle", &[i]);
            t.output(name, "rad", "angle", NO_INPUTS, move |s: &Self| s.angle[i])
                .shown_in("deg");
        }
        t.into_vec()
    }

    fn new(_ctx: &Context) -> Result<Self, String> {
        Ok(Pendulums {
            world: "flat.json".into(),
            lengths: vec![[1.0, 0.5, 0.25]; 2],
            ratio: 0.5,
            angle: vec![0.0; 2],
        })
    }

    fn do_step(&mut self, _ctx: &Context, _t: f64, _h: f64) -> Result<StepOutcome, String> {
        Ok(StepOutcome::Completed)
    }
}

#[test]
fn a_table_describes_itself_completely_and_validly() {
    let md = fmi_export::describe::model_description::<Pendulums>().unwrap();
    assert_eq!(model_description::validate(&md), vec![]);
    let names: Vec<_> = md.model_variables.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(names[1], "pendulum[1].length[1]");
    assert_eq!(names[6], "pendulum[2].length[3]");
    assert_eq!(names[8], "pendulum[1].angle");
    // Starts are read from a fresh instance through the same accessors the ABI uses.
    let xml = model_description::to_string(&md);
    assert!(xml.contains(r#"name="pendulum[1].length[2]""#));
    assert!(xml.contains(r#"start="0.5""#));
    // "1" declares no unit; "m" and "rad" (with its display unit) do.
    let units: Vec<_> = md
        .unit_definitions
        .iter()
        .map(|u| u.name.as_str())
        .collect();
    assert_eq!(units, ["m", "rad"]);
    assert_eq!(md.unit_definitions[1].display_units[0].name, "deg");
    // The shared parameter carries the annotation a master reads; no other variable does.
    let world = &md.model_variables[0].annotations;
    assert_eq!(world.len(), 1);
    assert_eq!(world[0].name, "acts-cosim");
    assert_eq!(world[0].content, "<SharedParameter/>");
    assert!(md.model_variables[1..]
        .iter()
        .all(|v| v.annotations.is_empty()));
    // The annotation survives our reader.
    let back = model_description::from_str(&xml).unwrap();
    assert_eq!(
        back.model_variables[0].annotations,
        md.model_variables[0].annotations
    );
    // Provenance from the workspace manifest.
    assert_eq!(md.version.as_deref(), Some(env!("CARGO_PKG_VERSION")));
    assert_eq!(md.license.as_deref(), Some("MIT OR Apache-2.0"));
}
