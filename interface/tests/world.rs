#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use acts_interface::world::*;

#[test]
fn shipped_worlds_parse_and_round_trip() {
    for text in [DEFAULT_WORLD_JSON, COLUMNS_WORLD_JSON] {
        let s = World::from_json(text).unwrap();
        assert!(!s.obstacles.is_empty());
        assert_eq!(World::from_json(&s.to_json()).unwrap(), s);
    }
    let d = World::default_world().unwrap();
    assert_eq!(d.start.position, [15.0, 0.0, 4.0]);
    assert_eq!(d.obstacles.iter().filter(|o| o.kind() == "box").count(), 3);
}

#[test]
fn every_shape_and_defaults() {
    let s = World::from_json(
        r#"{"obstacles":[
            {"type":"box","centre":[0,1,2],"half_extents":[1,2,3]},
            {"type":"cylinder","centre":[0,0,1],"radius":0.5,"height":2},
            {"type":"sphere","centre":[1,1,1],"radius":0.2}]}"#,
    )
    .unwrap();
    assert_eq!(s.start, Start::default());
    assert_eq!(
        s.obstacles[0],
        Obstacle::Box {
            centre: [0.0, 1.0, 2.0],
            half_extents: [1.0, 2.0, 3.0],
            yaw: 0.0
        }
    );
    assert_eq!(
        s.obstacles[2],
        Obstacle::Sphere {
            centre: [1.0, 1.0, 1.0],
            radius: 0.2
        }
    );
}

fn error_of(text: &str) -> String {
    World::from_json(text).unwrap_err().to_string()
}

#[test]
fn errors_name_the_problem() {
    let e = error_of(r#"{"obstacles":[{"type":"cone","centre":[0,0,0]}]}"#);
    assert!(e.contains("cone"), "{e}");
    let e = error_of(r#"{"obstacles":[{"type":"sphere","centre":[0,0,0]}]}"#);
    assert!(e.contains("radius"), "{e}");
    let e = error_of(r#"{"obstacles":[{"type":"sphere","centre":[0,0,0],"radius":1,"colour":1}]}"#);
    assert!(e.contains("colour"), "{e}");
    let e = error_of(r#"{"obstacles":[{"type":"sphere","centre":[0,0,0],"radius":-1}]}"#);
    assert!(e.contains("obstacle 0") && e.contains("radius"), "{e}");
    let e = error_of(
        r#"{"obstacles":[{"type":"sphere","centre":[0,0,0],"radius":1},
            {"type":"box","centre":[0,0,0],"half_extents":[1,0,1]}]}"#,
    );
    assert!(
        e.contains("obstacle 1") && e.contains("half_extents y"),
        "{e}"
    );
    let e = error_of(r#"{"obstacles": [}"#);
    assert!(e.contains("line 1"), "{e}");
    let e = error_of(r#"{"obstacle": []}"#);
    assert!(e.contains("obstacle"), "{e}");
}
