//! Malformed, wrong and unsupported models are refused with the element and the line at
//! fault; none of them imports as a different robot.

use crate::common::*;

use cdpr_import::caspr::{ImportOptions, import, import_files};
use cdpr_import::{ImportError, Input};
use nalgebra::Vector3;

fn ipanema(kind: &str) -> String {
    std::fs::read_to_string(caspr_dir().join(format!("IPAnema_1/IPAnema_1_{kind}.xml"))).unwrap()
}

fn import_texts(bodies: &str, cables: &str) -> Result<cdpr_import::caspr::Imported, ImportError> {
    import(bodies, cables, &ImportOptions::default())
}

/// Asserts `err` is about `input` at `line`, names `element` and says `needle`.
fn assert_at(err: &ImportError, input: Input, line: u32, element: &str, needle: &str) {
    let place = err.place().unwrap_or_else(|| panic!("no place: {err}"));
    assert_eq!(place.input, input, "{err}");
    assert_eq!(place.line, line, "{err}");
    let text = err.to_string();
    assert!(text.contains(&format!("<{element}>")), "{text}");
    assert!(text.contains(needle), "`{needle}` not in: {text}");
}

#[test]
fn a_truncated_file_is_malformed_at_its_end() {
    let full = ipanema("cables");
    let cut = &full[..full.find("cable 3").unwrap()];
    let err = import_texts(&ipanema("bodies"), cut).unwrap_err();
    assert!(matches!(err, ImportError::Malformed { .. }), "{err}");
    let place = err.place().unwrap();
    assert_eq!(place.input, Input::Cables);
    assert_eq!(
        place.line,
        u32::try_from(cut.lines().count()).unwrap(),
        "{err}"
    );
    assert!(err.to_string().contains("truncated"), "{err}");

    // A tag closed by the wrong name is reported where it happens.
    let bodies = ipanema("bodies").replace("</physical>", "</physicl>");
    let err = import_texts(&bodies, &ipanema("cables")).unwrap_err();
    assert!(matches!(err, ImportError::Malformed { .. }), "{err}");
    assert_eq!(
        err.place().unwrap().line,
        line_of(&bodies, "</physicl>"),
        "{err}"
    );
}

#[test]
fn a_wrong_number_of_coordinates_names_the_element_and_line() {
    let bodies =
        ipanema("bodies").replace(r#"q_initial="0 0 1.0 0 0 0""#, r#"q_initial="0 0 1.0 0 0""#);
    let err = import_texts(&bodies, &ipanema("cables")).unwrap_err();
    assert_at(
        &err,
        Input::Bodies,
        line_of(&bodies, "q_initial"),
        "joint",
        "expected 6 numbers, got 5",
    );
    assert!(err.to_string().contains("q_initial"), "{err}");

    let cables = ipanema("cables").replacen(
        "<location>2.0 1.5 2.0</location>",
        "<location>2.0 1.5</location>",
        1,
    );
    let err = import_texts(&ipanema("bodies"), &cables).unwrap_err();
    assert_at(
        &err,
        Input::Cables,
        line_of(&cables, "<location>2.0 1.5</location>"),
        "location",
        "expected 3 numbers, got 2",
    );

    let cables = ipanema("cables").replacen(
        "<force_max>720</force_max>",
        "<force_max>lots</force_max>",
        1,
    );
    let err = import_texts(&ipanema("bodies"), &cables).unwrap_err();
    assert_at(
        &err,
        Input::Cables,
        line_of(&cables, "lots"),
        "force_max",
        "`lots` is not a number",
    );
}

#[test]
fn an_unknown_or_unsupported_joint_type_is_refused() {
    let bodies = ipanema("bodies").replace("SPATIAL_EULER_XYZ", "SPATIAL_EULER_ZYX");
    let err = import_texts(&bodies, &ipanema("cables")).unwrap_err();
    assert!(matches!(err, ImportError::Invalid { .. }), "{err}");
    assert_at(
        &err,
        Input::Bodies,
        line_of(&bodies, "<joint"),
        "joint",
        "unknown joint type `SPATIAL_EULER_ZYX`",
    );

    let bodies = ipanema("bodies").replace(
        r#"type="SPATIAL_EULER_XYZ" q_initial="0 0 1.0 0 0 0" q_min="-4.5 -3.5 0.0 -3.1416 -3.1416 -3.1416" q_max="4.5 3.5 3.5 3.1416 3.1416 3.1416""#,
        r#"type="S_EULER_XYZ" q_initial="0 0 0""#,
    );
    let err = import_texts(&bodies, &ipanema("cables")).unwrap_err();
    assert!(matches!(err, ImportError::Unsupported { .. }), "{err}");
    assert_at(
        &err,
        Input::Bodies,
        line_of(&bodies, "<joint"),
        "joint",
        "spherical joint",
    );
}

#[test]
fn a_cable_needs_exactly_two_point_attachments() {
    // One attachment: cut cable 2's platform attachment.
    let full = ipanema("cables");
    let start = full.find("<location>0.06 0.06 0.0</location>").unwrap();
    let open = full[..start].rfind("<attachment>").unwrap();
    let close = start + full[start..].find("</attachment>").unwrap() + "</attachment>".len();
    let cables = format!("{}{}", &full[..open], &full[close..]);
    let err = import_texts(&ipanema("bodies"), &cables).unwrap_err();
    assert!(matches!(err, ImportError::Invalid { .. }), "{err}");
    // The <attachments> of cable 2.
    let cable2 = cables.find("cable 2").unwrap();
    let line = line_of(&cables[cable2..], "<attachments>") + line_of(&cables, "cable 2") - 1;
    assert_at(
        &err,
        Input::Cables,
        line,
        "attachments",
        "cable `cable 2` has 1 attachment(s)",
    );

    // Three: a cable routed through a second point on the frame.
    let extra =
        "<attachment><link>0</link><location>0 0 3</location></attachment>\n        </attachments>";
    let cables = full.replacen("</attachments>", extra, 1);
    let err = import_texts(&ipanema("bodies"), &cables).unwrap_err();
    assert!(matches!(err, ImportError::Unsupported { .. }), "{err}");
    assert_at(
        &err,
        Input::Cables,
        line_of(&cables, "<location>0 0 3"),
        "attachment",
        "3 attachments",
    );

    // Both on the frame.
    let cables = full.replacen("<link>1</link>", "<link>0</link>", 1);
    let err = import_texts(&ipanema("bodies"), &cables).unwrap_err();
    assert!(err.to_string().contains("links 0 and 0"), "{err}");
}

#[test]
fn spring_cables_pulleys_and_several_links_are_unsupported() {
    let cables = ipanema("cables").replacen("cable_ideal", "cable_linear_spring", 2);
    let err = import_texts(&ipanema("bodies"), &cables).unwrap_err();
    assert_at(
        &err,
        Input::Cables,
        line_of(&cables, "<cable_linear_spring"),
        "cable_linear_spring",
        "spring",
    );

    let cables = ipanema("cables").replacen(
        "<location>-2.0 1.5 2.0</location>",
        "<location>-2.0 1.5 2.0</location><cable_entry_vector>0 0 1</cable_entry_vector>",
        1,
    );
    let err = import_texts(&ipanema("bodies"), &cables).unwrap_err();
    assert_at(
        &err,
        Input::Cables,
        line_of(&cables, "<cable_entry_vector"),
        "cable_entry_vector",
        "not supported",
    );

    let cables = ipanema("cables")
        .replacen("<attachment>", "<attachment_base_pulley>", 1)
        .replacen("</attachment>", "</attachment_base_pulley>", 1);
    let err = import_texts(&ipanema("bodies"), &cables).unwrap_err();
    assert_at(
        &err,
        Input::Cables,
        line_of(&cables, "<attachment_base_pulley"),
        "attachment_base_pulley",
        "pulley",
    );

    let full = ipanema("bodies");
    let link = &full[full.find("<link_rigid").unwrap()
        ..full.find("</link_rigid>").unwrap() + "</link_rigid>".len()];
    let second = link
        .replace(r#"num="1""#, r#"num="2""#)
        .replace("<num>0</num>", "<num>1</num>");
    let bodies = full.replace("</link_rigid>", &format!("</link_rigid>\n      {second}"));
    let err = import_texts(&bodies, &ipanema("cables")).unwrap_err();
    assert!(matches!(err, ImportError::Unsupported { .. }), "{err}");
    assert_at(
        &err,
        Input::Bodies,
        line_of(&bodies, r#"num="2""#),
        "link_rigid",
        "multi-link",
    );
}

#[test]
fn wrong_values_and_references_are_named() {
    let cables = ipanema("cables").replacen(
        "<force_min>0.0</force_min>",
        "<force_min>800</force_min>",
        1,
    );
    let err = import_texts(&ipanema("bodies"), &cables).unwrap_err();
    assert_at(
        &err,
        Input::Cables,
        line_of(&cables, "<force_max>"),
        "force_max",
        "must exceed force_min",
    );

    let err = import(
        &ipanema("bodies"),
        &ipanema("cables"),
        &ImportOptions {
            cable_set: Some("nope"),
            ..Default::default()
        },
    )
    .unwrap_err();
    assert_at(
        &err,
        Input::Cables,
        line_of(&ipanema("cables"), "<cables"),
        "cables",
        "original, IROS_CASPR_2016",
    );

    let bodies = ipanema("bodies").replace("<mass>25.0</mass>", "<mass>0</mass>");
    let err = import_texts(&bodies, &ipanema("cables")).unwrap_err();
    assert_at(
        &err,
        Input::Bodies,
        line_of(&bodies, "<mass>"),
        "mass",
        "must be > 0",
    );

    let bodies = ipanema("bodies")
        .replace("<physical>", "<physics>")
        .replace("</physical>", "</physics>");
    let err = import_texts(&bodies, &ipanema("cables")).unwrap_err();
    assert_at(
        &err,
        Input::Bodies,
        line_of(&bodies, "<link_rigid"),
        "link_rigid",
        "missing <physical>",
    );

    let err = import(
        &ipanema("cables"),
        &ipanema("cables"),
        &ImportOptions::default(),
    )
    .unwrap_err();
    assert!(
        err.to_string()
            .contains("expected the root element <bodies_system>"),
        "{err}"
    );
}

#[test]
fn trajectories_name_their_points() {
    let trajectories = ipanema("trajectories");
    let options = |id| ImportOptions {
        trajectories_xml: Some(&trajectories),
        trajectory: Some(id),
        ..Default::default()
    };
    let err = import(&ipanema("bodies"), &ipanema("cables"), &options("traj_9")).unwrap_err();
    assert!(
        err.to_string()
            .contains("no joint trajectory `traj_9` (the file has: traj_1, traj_z_up)"),
        "{err}"
    );

    let short = trajectories.replacen("<q>1 0.5 0.5 0.3 0.0 -0.2</q>", "<q>1 0.5 0.5</q>", 1);
    let options = ImportOptions {
        trajectories_xml: Some(&short),
        trajectory: Some("traj_1"),
        ..Default::default()
    };
    let err = import(&ipanema("bodies"), &ipanema("cables"), &options).unwrap_err();
    assert_at(
        &err,
        Input::Trajectories,
        line_of(&short, "<q>1 0.5 0.5</q>"),
        "q",
        "expected 6 numbers, got 3",
    );

    // A task holds one orientation: traj_z_up does, traj_1 does not.
    let task = |id| ImportOptions {
        trajectories_xml: Some(&trajectories),
        trajectory: Some(id),
        trajectory_as_task: true,
        ..Default::default()
    };
    let scene = import(&ipanema("bodies"), &ipanema("cables"), &task("traj_z_up"))
        .unwrap()
        .scene;
    let t = scene.task.unwrap();
    assert_eq!(
        (t.start, t.goal),
        (Vector3::new(1.0, 1.0, 0.1), Vector3::new(1.0, 1.0, 0.2))
    );
    let err = import(&ipanema("bodies"), &ipanema("cables"), &task("traj_1")).unwrap_err();
    assert_at(
        &err,
        Input::Trajectories,
        line_of(&trajectories, "<q>1 0.5 0.5 0.3"),
        "q",
        "one orientation",
    );
}

#[test]
fn a_cable_of_zero_length_at_q_initial_names_the_pose() {
    // Cable 1's anchor on its attachment at q_initial (0, 0, 1).
    let cables = ipanema("cables").replacen(
        "<location>-2.0 1.5 2.0</location>",
        "<location>-0.06 0.06 1.0</location>",
        1,
    );
    let bodies = ipanema("bodies");
    let err = import_texts(&bodies, &cables).unwrap_err();
    assert!(matches!(err, ImportError::Scene { .. }), "{err}");
    assert_eq!(
        err.place().unwrap().line,
        line_of(&bodies, "q_initial"),
        "{err}"
    );
    assert!(err.to_string().contains("cable 1"), "{err}");
}

#[test]
fn options_and_files_are_checked_and_named() {
    let err = import(
        &ipanema("bodies"),
        &ipanema("cables"),
        &ImportOptions {
            ea: Some(-1.0),
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(
        matches!(err, ImportError::Option { name: "ea", .. }),
        "{err}"
    );
    let err = import(
        &ipanema("bodies"),
        &ipanema("cables"),
        &ImportOptions {
            platform_box: Some(Vector3::new(0.1, 0.0, 0.1)),
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(
        matches!(
            err,
            ImportError::Option {
                name: "platform_box",
                ..
            }
        ),
        "{err}"
    );

    // From files, the message starts with the file's path, line and column.
    let dir = std::env::temp_dir().join(format!("cdpr-import-errors-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bodies = dir.join("bodies.xml");
    std::fs::write(
        &bodies,
        ipanema("bodies")
            .replace("T_XYZ", "")
            .replace("SPATIAL_EULER_XYZ", "BALL"),
    )
    .unwrap();
    let cables = caspr_dir().join("IPAnema_1/IPAnema_1_cables.xml");
    let err = import_files(&bodies, &cables, None, &ImportOptions::default()).unwrap_err();
    let text = ipanema("bodies");
    let expected = format!("{}:{}:", bodies.display(), line_of(&text, "<joint"));
    assert!(err.to_string().starts_with(&expected), "{err}");
    let missing = dir.join("missing.xml");
    let err = import_files(&missing, &cables, None, &ImportOptions::default()).unwrap_err();
    assert!(matches!(err, ImportError::Io { .. }), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn explicit_ea_and_box_replace_the_defaults_without_warnings() {
    let options = ImportOptions {
        ea: Some(3.0e5),
        platform_box: Some(Vector3::new(0.2, 0.2, 0.05)),
        ..Default::default()
    };
    let imported = import(&ipanema("bodies"), &ipanema("cables"), &options).unwrap();
    assert!(
        imported
            .scene
            .robot
            .cables
            .iter()
            .all(|c| c.ea == Some(3.0e5))
    );
    assert_eq!(
        imported.scene.robot.platform.box_size,
        Some(Vector3::new(0.2, 0.2, 0.05))
    );
    assert!(imported.warnings.is_empty(), "{:?}", imported.warnings);
}
