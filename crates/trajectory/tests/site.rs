//! The site file: the embedded Blue Endeavour pen, overriding it, and errors.

use trajectory::Site;

#[test]
fn the_embedded_site_is_the_papers_pen() {
    let site = Site::blue_endeavour().unwrap();
    let pen = site.net_pen;
    assert_eq!(site.name, "Blue Endeavour");
    assert_eq!(pen.internal_diameter_m, 53.5);
    assert_eq!(pen.radius(), 26.75);
    assert_eq!(pen.depth_m, 15.0);
    assert_eq!(pen.mesh_size_m, 0.035);
    assert_eq!(pen.clearance_m, 2.0);
    assert_eq!(pen.centre, [0.0, 0.0]);
    assert_eq!(pen.distance_from_axis(33.75, 0.0), 33.75);
}

#[test]
fn another_site_file_overrides_it() {
    let dir = std::env::temp_dir().join(format!("trajectory-site-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("pen.toml");
    std::fs::write(
        &path,
        "name = \"test pen\"\n[net_pen]\ncentre = [5.0, -2.0]\ninternal_diameter_m = 40.0\ndepth_m = 10.0\nmesh_size_m = 0.03\nclearance_m = 3.0\n",
    )
    .unwrap();
    let site = Site::from_path(&path).unwrap();
    assert_eq!(site.net_pen.keep_out_radius(), 23.0);
    assert_eq!(site.net_pen.distance_from_axis(5.0, 1.0), 3.0);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_site_files_name_the_file_and_field() {
    let good = trajectory::site::BLUE_ENDEAVOUR_TOML;
    let cases = [
        (
            good.replace("depth_m = 15.0", "depth_m = -15.0"),
            "net_pen.depth_m",
        ),
        (
            good.replace("clearance_m = 2.0", "clearance_m = -1.0"),
            "net_pen.clearance_m",
        ),
        (good.replace("mesh_size_m = 0.035", "mesh = 0.035"), "mesh"),
        (
            good.replace(
                "internal_diameter_m = 53.5",
                "internal_diameter_m = \"wide\"",
            ),
            "internal_diameter_m",
        ),
    ];
    for (text, needle) in cases {
        let err = Site::parse(&text, "pen.toml").unwrap_err();
        let message = err.to_string();
        assert!(message.starts_with("pen.toml: "), "{message}");
        assert!(message.contains(needle), "{needle}: {message}");
    }
    let missing = Site::from_path(std::path::Path::new("/nonexistent/pen.toml")).unwrap_err();
    assert!(missing.to_string().contains("/nonexistent/pen.toml"));
}
