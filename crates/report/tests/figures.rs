//! Figures are written as PNG and SVG of the same size, with their text in both.

mod common;
use common::{out_dir, png_size};

use report::{save, LineChart, Series, TopView, TrajectoryDrawing, View3d};

#[test]
fn a_line_chart_has_its_title_axes_and_series_in_png_and_svg() {
    let chart = LineChart {
        title: "position error".into(),
        note: "test".into(),
        x_label: "time [s]".into(),
        y_label: "‖e_η₁‖ [m]".into(),
        series: vec![
            Series {
                name: "CO-MPC1".into(),
                points: (0..50)
                    .map(|i| (i as f64, (i as f64 * 0.1).sin()))
                    .collect(),
            },
            Series {
                name: "EO-MPC1".into(),
                points: (0..50)
                    .map(|i| (i as f64, (i as f64 * 0.1).cos()))
                    .collect(),
            },
        ],
    };
    let dir = out_dir("line");
    let files = save(&chart, &dir, "errors").unwrap();
    let png = std::fs::read(&files.png).unwrap();
    assert_eq!(png_size(&png), (1100, 750));
    let svg = std::fs::read_to_string(&files.svg).unwrap();
    assert!(svg.starts_with("<svg width=\"1100\" height=\"750\""));
    for text in [
        "position error",
        "time [s]",
        "‖e_η₁‖ [m]",
        "CO-MPC1",
        "EO-MPC1",
    ] {
        assert!(svg.contains(text), "SVG lacks {text:?}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_trajectory_figures_label_the_reconstruction_the_pen_and_the_ends() {
    let preset = trajectory::preset("blue-endeavour").unwrap();
    let traj = preset.trajectory().unwrap();
    let pen = trajectory::Site::blue_endeavour().unwrap().net_pen;
    let drawing = TrajectoryDrawing::new(
        &traj,
        &pen,
        "Blue Endeavour",
        "reconstructed trajectory",
        "reconstructed trajectory",
    )
    .with_landmarks((preset.landmarks)());
    assert!(
        drawing
            .landmarks
            .iter()
            .all(|l| drawing.path.contains(&l.at)),
        "landmarks sit on the path"
    );
    let dir = out_dir("traj");
    for (files, size) in [
        (
            save(&TopView(drawing.clone()), &dir, "top").unwrap(),
            (1400, 1000),
        ),
        (
            save(&View3d(drawing.clone()), &dir, "view3d").unwrap(),
            (1500, 1000),
        ),
    ] {
        let png = std::fs::read(&files.png).unwrap();
        assert_eq!(png_size(&png), size);
        assert!(
            png.len() > 30_000,
            "{} looks blank ({} bytes)",
            files.png.display(),
            png.len()
        );
        let svg = std::fs::read_to_string(&files.svg).unwrap();
        for text in [
            "reconstructed trajectory",
            "start [33.75, 0.00, -1.00] m",
            "end [33.75, 0.00, -5.00] m",
            "D = 53.5 m",
            "half-circle turn",
        ] {
            assert!(svg.contains(text), "{} lacks {text:?}", files.svg.display());
        }
    }
    let top = std::fs::read_to_string(dir.join("top.svg")).unwrap();
    assert!(top.contains("net + 2 m clearance") && top.contains("waypoints (88)"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn text_is_rasterised_into_the_png() {
    // The embedded font draws glyphs: two charts that differ only in their title differ.
    let chart = |title: &str| LineChart {
        title: title.into(),
        note: String::new(),
        x_label: "x [m]".into(),
        y_label: "y [m]".into(),
        series: vec![Series {
            name: "s".into(),
            points: vec![(0.0, 0.0), (1.0, 1.0)],
        }],
    };
    let dir = out_dir("glyphs");
    let a = std::fs::read(save(&chart("Aaaa"), &dir, "a").unwrap().png).unwrap();
    let b = std::fs::read(save(&chart("Bbbb"), &dir, "b").unwrap().png).unwrap();
    assert_ne!(a, b);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_unwritable_place_is_an_error_naming_the_file() {
    let chart = LineChart {
        title: "t".into(),
        note: String::new(),
        x_label: "x".into(),
        y_label: "y".into(),
        series: vec![],
    };
    let err = save(&chart, std::path::Path::new("/nonexistent/dir"), "f").unwrap_err();
    assert!(err.file.contains("/nonexistent/dir/f."), "{err}");
}
