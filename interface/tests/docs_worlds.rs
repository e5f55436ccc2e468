//! docs/interface.md shows the shipped worlds in full ("The shipped worlds, in full"): the page must
//! show each file exactly as it is, so that what an outsider reads is what the FMUs load.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

use acts_interface::world::{COLUMNS_WORLD_JSON, DEFAULT_WORLD_JSON};

#[test]
fn the_interface_page_shows_the_shipped_worlds_as_they_are() {
    let page = include_str!("../../docs/interface.md");
    let section = page
        .split("## The shipped worlds, in full")
        .nth(1)
        .expect("docs/interface.md has the section")
        .split("\n## ")
        .next()
        .unwrap();
    let blocks: Vec<&str> = section
        .split("```json\n")
        .skip(1)
        .map(|b| b.split("\n```").next().unwrap())
        .collect();
    assert_eq!(blocks.len(), 2, "two worlds shown");
    assert_eq!(blocks[0], DEFAULT_WORLD_JSON.trim_end(), "default.json");
    assert_eq!(blocks[1], COLUMNS_WORLD_JSON.trim_end(), "columns.json");
}
