//! The one vendor convention this project adds to FMI 2.0: a parameter that every connected peer
//! with a parameter of the same name must be given the same value of (the closed loop's obstacle
//! world). The exporter (`fmi-export`) writes it, the master (`co-sim-master`) checks it; both take
//! the names from here. In a ScalarVariable:
//!
//! ```xml
//! <Annotations><Tool name="acts-cosim"><SharedParameter/></Tool></Annotations>
//! ```

use crate::ToolAnnotation;

/// The `<Tool name>` of the annotation.
pub const TOOL: &str = "acts-cosim";
/// The element inside it that declares the parameter shared.
pub const ELEMENT: &str = "SharedParameter";

/// The annotation as an exporter writes it.
pub fn annotation() -> ToolAnnotation {
    ToolAnnotation {
        name: TOOL.into(),
        content: format!("<{ELEMENT}/>"),
    }
}
