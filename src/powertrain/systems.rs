//! The SSP systems that ship with the FMUs (docs/powertrain.md, "Shipped systems"), written by
//! `wheelroad fmu` into its output folder:
//!
//! - `powertrain_mis2.ssp`: Driver + Engine + Mis2 on an ISO 8608 class C road. The driver holds
//!   36 km/h, then steps to 50 km/h at 30 s; its shift schedule commands Mis2's gear
//!   (`drive.gearCommand`), one upshift from gear 8 to 9 on the way.
//! - `tatra_road.ssp`: Road.fmu + Tatra815 with `road.source = inputs`. Road.fmu gives the
//!   heights and rates (`road.<tyre>.z`, `road.<tyre>.zdot`) at the six tyre positions
//!   (`tyre.<tyre>.x`), with the road settings of Tatra815's internal `iso8608` source, so that
//!   the system reproduces Tatra815 on its own road; both filter the road over the tyre's contact
//!   length ([`TATRA_CONTACT_LENGTH`]).
//!
//! Every system embeds the integer-switch FMUs (`wheelroad fmu --enumerations-as-integers`):
//! libcosim ignores FMI Enumerations, and an Enumeration bound by its number with `ssv:Integer`
//! would be dropped. With the switches as Integers the same .ssp runs unchanged in the bundled
//! master, in fmpy's `simulate_ssp` and in libcosim. Each SSD carries its DefaultExperiment and the
//! communication step (the OSP annotation, [`crate::fmu::ssp`]).

use std::path::{Path, PathBuf};

use crate::fmu::ssp::{Component, Connection, ConnectorType, ParamValue, System};
use crate::model::EnumType;
use crate::powertrain::road_fmu::TRACK;
use crate::road::source::{ROAD_CLASS, ROAD_SOURCE};
use crate::road::Track;
use crate::vehicle::tatra815::{TYRES, TYRE_TRACK};

/// The communication step of the shipped systems [s].
pub const STEP: f64 = 1e-3;

/// The powertrain system's target speeds [m/s] and the time of the step between them [s].
pub const HOLD_SPEED: f64 = 36.0 / 3.6;
pub const STEP_SPEED: f64 = 50.0 / 3.6;
pub const STEP_TIME: f64 = 30.0;
/// The powertrain system's stop time [s].
pub const POWERTRAIN_STOP: f64 = 45.0;
/// Tatra815's constant speed in `tatra_road.ssp` [m/s] and its stop time [s].
pub const TATRA_SPEED: f64 = 10.0;
pub const TATRA_STOP: f64 = 10.0;
/// The tyre contact length of `tatra_road.ssp`'s road [m]: `road.iso.contactLength`, bound in
/// Road.fmu and in Tatra815's own road settings. A point contact on an ISO 8608 profile (w = 2,
/// a flat slope spectrum up to the grid's wave-number limit) gives damped tyre forces that grow
/// without bound as the grid is refined (docs/road-commands.md, the pavement-load convergence);
/// the moving average over 0.25 m, the IRI's (Sayers, 1995), filters out what a tyre's contact
/// patch does not feel (2√(2Rδ) ≈ 0.35 m front, 0.30 m rear on the Tatra 815 at its static
/// loads, R ≈ 0.6 m). The filtered road is interpolated C¹ ([`crate::road::Profile::smooth`]),
/// and the damped forces converge in the grid and in the communication step
/// (docs/powertrain.md, "Jacobi and the road").
pub const TATRA_CONTACT_LENGTH: f64 = 0.25;

/// The shared road: ISO 8608 class C, seed 1, a periodic profile of 409.6 m (longer than any run
/// of the shipped systems).
pub const ROAD_CLASS_ITEM: &str = "C";
pub const ROAD_LENGTH: f64 = 409.6;

/// Where the FMUs of a system come from: `dir/<identifier>.fmu`.
#[derive(Clone, Debug)]
pub struct FmuDir(pub PathBuf);

impl FmuDir {
    fn fmu(&self, id: &str) -> PathBuf {
        self.0.join(format!("{id}.fmu"))
    }
}

fn item(e: &EnumType, name: &str) -> i32 {
    e.value_of(name).unwrap_or_else(|| panic!("{} has no item {name:?}", e.name))
}

fn real(n: &str, v: f64) -> (String, ParamValue) {
    (n.to_string(), ParamValue::Real(v))
}

fn int(n: &str, v: i32) -> (String, ParamValue) {
    (n.to_string(), ParamValue::Integer(v))
}

fn link(a: &str, b: &str, c: &str, d: &str, ty: ConnectorType) -> Connection {
    Connection { from: (a.into(), b.into()), to: (c.into(), d.into()), ty }
}

/// The road parameters both road models of a system share (`road.source` apart).
pub fn road_parameters() -> Vec<(String, ParamValue)> {
    vec![int("road.iso.class", item(&ROAD_CLASS, ROAD_CLASS_ITEM)), real("road.iso.length", ROAD_LENGTH)]
}

/// `powertrain_mis2.ssp` (module documentation). Mis2's gear is commanded by the driver's shift
/// schedule (`Driver.drive.gearCommand` → `Mis2.drive.gearCommand`).
pub fn powertrain_mis2(f: &FmuDir) -> System {
    let r = ConnectorType::Real;
    // The road grid covers the whole run at the highest target speed, with a margin.
    let grid = STEP_SPEED * POWERTRAIN_STOP + 30.0;
    let mut mis2 = vec![
        int("road.source", item(&ROAD_SOURCE, "iso8608")),
        real("road.grid.length", grid),
        real("vehicle.speed0", HOLD_SPEED),
    ];
    mis2.extend(road_parameters());
    mis2.extend(gear_parameters());
    System {
        name: "powertrain_mis2".into(),
        components: vec![
            Component {
                name: "Driver".into(),
                fmu: f.fmu("Driver"),
                parameters: driver_parameters(),
                outputs: vec![("driver.target".into(), r), ("driver.shiftCount".into(), ConnectorType::Integer)],
            },
            Component {
                name: "Engine".into(),
                fmu: f.fmu("Engine"),
                parameters: vec![],
                outputs: vec![("engine.fullLoadTorque".into(), r), ("engine.power".into(), r)],
            },
            Component {
                name: "Mis2".into(),
                fmu: f.fmu("Mis2"),
                parameters: mis2,
                outputs: vec![
                    ("drive.clutch.torque".into(), r),
                    ("drive.ratioInUse".into(), r),
                    ("drive.gearInUse".into(), ConnectorType::Integer),
                ],
            },
        ],
        connections: powertrain_connections(),
        start: 0.0,
        stop: POWERTRAIN_STOP,
        step: Some(STEP),
    }
}

/// The driver: 36 km/h, a step to 50 km/h at 30 s; the integrator starts at the throttle that
/// holds 36 km/h (about 6 %, docs/powertrain.md "Coupling them"), so the run settles at once.
fn driver_parameters() -> Vec<(String, ParamValue)> {
    vec![
        real("driver.targetSpeed", HOLD_SPEED),
        real("driver.step.time", STEP_TIME),
        real("driver.step.height", STEP_SPEED - HOLD_SPEED),
        real("driver.throttle0", 0.06),
        real("driver.shift.upSpeed", UP_SPEED),
        int("driver.gears", crate::vehicle::mis2::NGEARS as i32),
        int("driver.gear0", START_GEAR as i32),
    ]
}

/// The start gear: gear 8 of Mis2's 12-speed table (i = 7.16), the engine at 1370 rpm at 36 km/h;
/// the step to 50 km/h takes it past the upshift speed ([`UP_SPEED`]) into gear 9 (i = 5.5, Mišún's
/// 5th). Mis2's `drive.gear` parameter (used while the command is 0, as in fmpy's first step,
/// where every connector starts at 0) is set to the same ratio.
pub const START_GEAR: usize = 8;
/// The driver's upshift speed [rad/s] (1600 rpm): gear 9 at the 50 km/h target (1460 rpm, up to
/// 1490 rpm at the speed's peak) stays clear of it, so the run has exactly one upshift.
pub const UP_SPEED: f64 = 1600.0 * crate::powertrain::engine::RPM;

fn gear_parameters() -> Vec<(String, ParamValue)> {
    vec![
        int("drive.gear", item(&crate::vehicle::mis2::GEAR, "ratio")),
        real("drive.ratio", crate::vehicle::mis2::DEFAULT_RATIOS[START_GEAR - 1]),
    ]
}

fn powertrain_connections() -> Vec<Connection> {
    let r = ConnectorType::Real;
    vec![
        link("Driver", "engine.throttle", "Engine", "engine.throttle", r),
        link("Driver", "brake.torque", "Mis2", "brake.torque", r),
        link("Engine", "engine.torque", "Mis2", "drive.engine.torque", r),
        link("Mis2", "drive.engine.speed", "Engine", "engine.speed", r),
        link("Mis2", "drive.engine.speed", "Driver", "engine.speed", r),
        link("Mis2", "vehicle.speed", "Driver", "vehicle.speed", r),
        link("Mis2", "vehicle.x", "Driver", "vehicle.x", r),
        link("Driver", "drive.gearCommand", "Mis2", "drive.gearCommand", ConnectorType::Integer),
    ]
}

/// `tatra_road.ssp` (module documentation). Tatra815 drives at [`TATRA_SPEED`] (its
/// `vehicle.speed` input, bound); Road.fmu's contact j is Tatra815's tyre j on its track, its
/// speed input `contact[j].v` bound to the same speed, so `contact[j].zdot` = v·∂z/∂x as inside
/// Tatra815.
pub fn tatra_road(f: &FmuDir) -> System {
    let r = ConnectorType::Real;
    let mut road = vec![int("road.source", item(&ROAD_SOURCE, "iso8608"))];
    road.extend(road_parameters());
    road.push(real("road.iso.contactLength", TATRA_CONTACT_LENGTH));
    let mut connections = Vec::new();
    for (j, (tyre, track)) in TYRES.iter().zip(TYRE_TRACK).enumerate() {
        let c = j + 1;
        let side = if track == Track::Left { "left" } else { "right" };
        road.push(int(&format!("contact[{c}].track"), item(&TRACK, side)));
        road.push(real(&format!("contact[{c}].v"), TATRA_SPEED));
        connections.push(link("Tatra815", &format!("tyre.{tyre}.x"), "Road", &format!("contact[{c}].x"), r));
    }
    for (j, tyre) in TYRES.iter().enumerate() {
        let c = j + 1;
        connections.push(link("Road", &format!("contact[{c}].z"), "Tatra815", &format!("road.{tyre}.z"), r));
        connections.push(link("Road", &format!("contact[{c}].zdot"), "Tatra815", &format!("road.{tyre}.zdot"), r));
    }
    let mut tatra = vec![int("road.source", item(&ROAD_SOURCE, "inputs")), real("vehicle.speed", TATRA_SPEED)];
    tatra.extend(road_parameters());
    tatra.push(real("road.iso.contactLength", TATRA_CONTACT_LENGTH));
    System {
        name: "tatra_road".into(),
        components: vec![
            Component {
                name: "Tatra815".into(),
                fmu: f.fmu("Tatra815"),
                parameters: tatra,
                outputs: TYRES.iter().map(|t| (format!("tyre.{t}.Fz"), r)).chain([("body.z".into(), r)]).collect(),
            },
            Component { name: "Road".into(), fmu: f.fmu("Road"), parameters: road, outputs: vec![] },
        ],
        connections,
        start: 0.0,
        stop: TATRA_STOP,
        step: Some(STEP),
    }
}

/// Tatra815 of `tatra_road` (or of a variant of it, its bindings changed) alone on its internal
/// road: Road.fmu and the connections dropped, `road.source = iso8608` with the same `road.iso.*`
/// bindings, so it drives the road Road.fmu gave it (the reference of docs/powertrain.md,
/// "Jacobi and the road").
pub fn tatra_alone(coupled: &System) -> System {
    let mut alone = coupled.clone();
    alone.connections.clear();
    alone.components.retain(|c| c.name == "Tatra815");
    for c in &mut alone.components {
        c.parameters.retain(|(n, _)| n != "road.source");
        c.parameters.push(int("road.source", item(&ROAD_SOURCE, "iso8608")));
    }
    alone
}

/// The shipped systems: (file name, system).
pub fn shipped(f: &FmuDir) -> Vec<(&'static str, System)> {
    vec![("powertrain_mis2.ssp", powertrain_mis2(f)), ("tatra_road.ssp", tatra_road(f))]
}

/// The models the shipped systems embed.
pub const EMBEDDED: [&str; 5] = ["Driver", "Engine", "Mis2", "Road", "Tatra815"];

/// Writes every shipped system into `out` (`wheelroad fmu`): the integer-switch FMUs of
/// [`EMBEDDED`] are packaged with `lib` into a temporary folder and embedded. Returns the paths.
pub fn write_shipped(lib: &Path, out: &Path) -> Result<Vec<PathBuf>, String> {
    let tmp = tempfile::tempdir().map_err(|e| format!("cannot create a temporary folder: {e}"))?;
    for id in EMBEDDED {
        let m = crate::registry::by_identifier(id).ok_or_else(|| format!("this build registers no {id}"))?;
        crate::fmu::package::write_fmu_as(m, lib, tmp.path(), true).map_err(|e| format!("{id}.fmu: {e}"))?;
    }
    let dir = FmuDir(tmp.path().to_owned());
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let mut written = Vec::new();
    for (file, sys) in shipped(&dir) {
        let path = out.join(file);
        sys.write(&path)?;
        written.push(path);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_systems_check_and_name_their_step() {
        let f = FmuDir("/x".into());
        for (file, sys) in shipped(&f) {
            let text = sys.ssd().unwrap_or_else(|e| panic!("{file}: {e}"));
            let ssd = crate::master::cosim::parse_ssd(&text, &|_| Err("no files".into())).unwrap();
            assert_eq!(ssd.step_size, Some(STEP), "{file}");
            assert_eq!(ssd.stop_time, Some(sys.stop), "{file}");
        }
        // Every Tatra815 tyre is fed height and rate, from the contact on its own track.
        let t = tatra_road(&f);
        for tyre in TYRES {
            for q in ["z", "zdot"] {
                assert!(t.connections.iter().any(|k| k.to.1 == format!("road.{tyre}.{q}")), "road.{tyre}.{q}");
            }
        }
    }
}
