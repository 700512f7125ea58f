//! The command line, declared with clap (builder API: no proc-macro
//! dependency). `analyze` keeps its flags: clap checks them and hands the same
//! words to `cli_analyze`, which owns their meaning.

use std::path::PathBuf;

use clap::{value_parser, Arg, ArgAction, ArgMatches, Command};

use crate::campaign::{self, Executor};

fn command() -> Command {
    Command::new("heli-fmu")
        .about(
            "Yamaha R-50 helicopter FMUs (Dharmayanda et al., Table 3) with LQR.\n\
             Without a command: the main job (package the FMUs, run the paper's scenarios through them into \
             target/paper/).",
        )
        .subcommand(Command::new("package").about("Write the four FMUs and HelicopterSystem.ssp into target/fmu/ (FMI 2.0), the FMI 3.0 FMUs into target/fmu/fmi3/").arg(
            Arg::new("platforms").long("platforms").value_name("DIR").value_parser(value_parser!(PathBuf)).help(
                "Package DIR/linux64/libheli_fmu.so, DIR/win64/heli_fmu.dll and DIR/darwin64/libheli_fmu.dylib \
                     (scripts/release.sh builds them) instead of this build's library",
            ),
        ))
        .subcommand(analyze())
        .subcommand(campaign_command())
        .subcommand(chunk_command())
        .subcommand(steps_command())
        .subcommands(platform_commands())
}

/// The cross-platform checks (`cli_platform`): positional arguments only.
fn platform_commands() -> Vec<Command> {
    let positional = |name: &'static str, help: &'static str| Arg::new(name).required(true).help(help);
    let fmu_dir = || positional("FMU_DIR", "Folder of the packaged FMUs");
    vec![
        Command::new("run-fmus")
            .about("The main job's scenarios through the FMUs of FMU_DIR (no packaging) into OUT_DIR")
            .arg(fmu_dir())
            .arg(positional("OUT_DIR", "Where the CSVs and the report go")),
        Command::new("state-save")
            .about("Scenario 5b: serialise the state half way into BLOB, the uninterrupted rest into CSV")
            .arg(fmu_dir())
            .arg(positional("BLOB", "The serialised FMU state"))
            .arg(positional("CSV", "The rest of the run")),
        Command::new("state-resume")
            .about("Restore BLOB into a fresh instance and write the rest of the run into CSV")
            .arg(fmu_dir())
            .arg(positional("BLOB", "The serialised FMU state"))
            .arg(positional("CSV", "The rest of the run")),
        Command::new("bench-dostep")
            .about("Median ns per fmi2DoStep of the FMUs in FMU_DIR, with this platform's library")
            .arg(fmu_dir())
            .arg(positional("STEPS", "Steps per measurement (> 0)")),
    ]
}

fn analyze() -> Command {
    let choice = |name: &'static str, values: [&'static str; 2], help: &'static str| {
        Arg::new(name).long(name).value_parser(values).help(help)
    };
    Command::new("analyze")
        .about("Eigenvalues (beside Table 2), controllability, LQR gain, closed-loop poles, stability margins")
        .arg(choice("flight", ["axial", "forward"], "Flight condition (Table 3 column) [default: forward]"))
        .arg(choice("variant", ["paper", "physical"], "Reading of eq. (11) [default: paper]"))
        .arg(choice("controller", ["continuous", "digital"], "The paper's continuous LQR or the sampled-data one"))
        .arg(
            Arg::new("sample-period")
                .long("sample-period")
                .value_parser(value_parser!(f64))
                .help("Digital controller's sample period in s [default: 0.01]"),
        )
        .arg(Arg::new("delay").long("delay").value_parser(["0", "1"]).help("Digital controller's delay in samples"))
        .arg(choice("weights", ["paper", "bryson"], "LQR weights [default: paper]"))
        .arg(Arg::new("json").long("json").action(ArgAction::SetTrue).help("One JSON object instead of text"))
}

fn campaign_command() -> Command {
    Command::new("campaign")
        .about("Monte-Carlo campaign of the packaged FMU under uncertain Table 3 derivatives (docs/CAMPAIGN.md)")
        .arg(Arg::new("spec").required(true).value_parser(value_parser!(PathBuf)).help("The spec (TOML; - for stdin)"))
        .arg(
            Arg::new("jobs")
                .long("jobs")
                .short('j')
                .value_parser(value_parser!(u64).range(1..))
                .help("Threads [default: the available cores]"),
        )
        .arg(
            Arg::new("scheduler")
                .long("scheduler")
                .value_name("tcp://HOST:PORT")
                .help("Run the chunks on this dask.distributed cluster (HELI_PYTHON: its Python)"),
        )
        .arg(
            Arg::new("chunk")
                .long("chunk")
                .value_parser(value_parser!(u64).range(1..))
                .help("Runs per dask task [default: 50]"),
        )
        .arg(
            Arg::new("out")
                .long("out")
                .value_parser(value_parser!(PathBuf))
                .help("Output folder [default: target/campaign/<spec name>]"),
        )
        .arg(
            Arg::new("fmu-dir")
                .long("fmu-dir")
                .value_parser(value_parser!(PathBuf))
                .help("Folder of Helicopter.fmu and Turbulence.fmu [default: package them into target/fmu/]"),
        )
        .arg(
            Arg::new("fresh").long("fresh").action(ArgAction::SetTrue).help(
                "Discard a table already in --out [default: continue it if the same spec, FMUs and runner made it]",
            ),
        )
}

/// One dask task: the rows of a range of runs on stdout.
fn chunk_command() -> Command {
    Command::new("campaign-chunk")
        .hide(true)
        .arg(Arg::new("spec").required(true).value_parser(value_parser!(PathBuf)))
        .arg(Arg::new("fmu-dir").long("fmu-dir").required(true).value_parser(value_parser!(PathBuf)))
        .arg(Arg::new("first").long("first").required(true).value_parser(value_parser!(u64)))
        .arg(Arg::new("count").long("count").required(true).value_parser(value_parser!(u64)))
        .arg(Arg::new("jobs").long("jobs").value_parser(value_parser!(u64).range(1..)))
}

/// The steps of run 0 alone, on instances initialised once (BENCHMARKS.md).
fn steps_command() -> Command {
    Command::new("campaign-steps")
        .hide(true)
        .arg(Arg::new("spec").required(true).value_parser(value_parser!(PathBuf)))
        .arg(Arg::new("fmu-dir").long("fmu-dir").required(true).value_parser(value_parser!(PathBuf)))
        .arg(Arg::new("steps").long("steps").required(true).value_parser(value_parser!(u64).range(1..)))
}

fn jobs(m: &ArgMatches) -> usize {
    m.get_one::<u64>("jobs")
        .map(|&n| n as usize)
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
}

/// Parses the arguments and runs the command. Clap's own errors (an unknown
/// flag, a bad value) name the argument and exit with status 2.
pub fn dispatch() -> Result<(), String> {
    let matches = command().get_matches();
    match matches.subcommand() {
        None => crate::run_main_job(),
        Some(("package", m)) => crate::package_command(m.get_one::<PathBuf>("platforms").map(PathBuf::as_path)),
        Some(("analyze", m)) => {
            let mut words = Vec::new();
            for flag in ["flight", "variant", "controller", "delay", "weights"] {
                if let Some(v) = m.get_one::<String>(flag) {
                    words.extend([format!("--{flag}"), v.clone()]);
                }
            }
            if let Some(ts) = m.get_one::<f64>("sample-period") {
                words.extend(["--sample-period".to_string(), ts.to_string()]);
            }
            if m.get_flag("json") {
                words.push("--json".into());
            }
            crate::cli_analyze::run(&words)
        }
        Some(("campaign", m)) => run_campaign(m),
        Some(("campaign-steps", m)) => {
            let (spec, _) = campaign::read_spec(m.get_one::<PathBuf>("spec").expect("required"))?;
            let fmu_dir = m.get_one::<PathBuf>("fmu-dir").expect("required");
            let steps = *m.get_one::<u64>("steps").expect("required");
            let cpu = campaign::time_steps(&spec, fmu_dir, steps)?.ok_or("this platform has no CPU clock")?;
            println!("{steps} steps in {cpu:.6} CPU s ({:.1} ns per step)", cpu / steps as f64 * 1e9);
            Ok(())
        }
        Some(("campaign-chunk", m)) => {
            let (spec, _) = campaign::read_spec(m.get_one::<PathBuf>("spec").expect("required"))?;
            let fmu_dir = m.get_one::<PathBuf>("fmu-dir").expect("required");
            let first = *m.get_one::<u64>("first").expect("required");
            let count = *m.get_one::<u64>("count").expect("required");
            let rows = campaign::chunk(&spec, fmu_dir, first, count, jobs(m))?;
            print!("{rows}");
            Ok(())
        }
        Some((other, m)) => {
            let names: &[&str] = match other {
                "run-fmus" => &["FMU_DIR", "OUT_DIR"],
                "state-save" | "state-resume" => &["FMU_DIR", "BLOB", "CSV"],
                "bench-dostep" => &["FMU_DIR", "STEPS"],
                _ => &[],
            };
            let args: Vec<String> = names.iter().filter_map(|name| m.get_one::<String>(name).cloned()).collect();
            crate::cli_platform::run(other, &args).unwrap_or_else(|| Err(format!("unknown command {other}")))
        }
    }
}

fn run_campaign(m: &ArgMatches) -> Result<(), String> {
    let spec_path = m.get_one::<PathBuf>("spec").expect("required");
    let (spec, text) = campaign::read_spec(spec_path)?;
    let executor = match m.get_one::<String>("scheduler") {
        Some(address) => {
            Executor::Dask { scheduler: address.clone(), chunk: m.get_one::<u64>("chunk").copied().unwrap_or(50) }
        }
        None => Executor::Local { jobs: jobs(m) },
    };
    let fmu_dir = match m.get_one::<PathBuf>("fmu-dir") {
        Some(dir) => dir.clone(),
        None => {
            let fmus = crate::package_host()?;
            fmus[0].parent().ok_or("the FMU has no folder")?.to_path_buf()
        }
    };
    let name = spec_path.file_stem().map_or("stdin".into(), |s| s.to_string_lossy().into_owned());
    let out = match m.get_one::<PathBuf>("out") {
        Some(dir) => dir.clone(),
        None => crate::target_dir()?.join("campaign").join(if name == "-" { "stdin" } else { &name }),
    };
    let outputs = campaign::run(&spec, &text, &fmu_dir, &out, &executor, m.get_flag("fresh"))?;
    let ran = outputs.runs - outputs.resumed;
    if outputs.resumed > 0 {
        println!("continued the table in {}: {} of {} runs were done", out.display(), outputs.resumed, outputs.runs);
    }
    println!("{ran} runs in {:.2} s ({:.1} runs/s)", outputs.seconds, ran as f64 / outputs.seconds.max(1e-9));
    if let (Executor::Local { .. }, Some(cpu)) = (&executor, outputs.cpu_seconds) {
        println!("{cpu:.3} CPU s for the runs ({:.1} µs per run)", cpu / ran.max(1) as f64 * 1e6);
    }
    println!("wrote {}\nwrote {}", outputs.csv.display(), outputs.summary_path.display());
    for plot in &outputs.plots {
        println!("wrote {}", plot.display());
    }
    Ok(())
}
