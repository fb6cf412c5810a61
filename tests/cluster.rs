//! The cluster templates of `tools/cluster/`: the Slurm array script driven by a
//! stand-in `sbatch` that runs each array task and then the merge as Slurm would (with
//! SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT and SLURM_CPUS_PER_TASK set), and the
//! Kubernetes Indexed Job's command line run as one of its pods (JOB_COMPLETION_INDEX set).

mod common;

use std::path::Path;
use std::process::Command;

use common::{narrows, stderr};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// A stand-in for `sbatch --parsable [--array=0-N] [--dependency=...] --wrap=CMD ...`: runs
/// CMD once per array index (or once), in order, and prints a job id.
const FAKE_SBATCH: &str = r#"#!/usr/bin/env bash
set -euo pipefail
array=""; wrap=""
for a in "$@"; do
  case "$a" in
    --array=*) array="${a#--array=}" ;;
    --wrap=*) wrap="${a#--wrap=}" ;;
  esac
done
export SLURM_CPUS_PER_TASK=2
if [ -n "$array" ]; then
  last="${array#0-}"
  for i in $(seq 0 "$last"); do
    SLURM_ARRAY_TASK_ID=$i SLURM_ARRAY_TASK_COUNT=$((last + 1)) bash -c "$wrap" >/dev/null 2>&1
  done
else
  bash -c "$wrap" >/dev/null 2>&1
fi
echo $RANDOM
"#;

#[test]
fn the_slurm_array_script_runs_every_shard_then_merges() {
    let dir = tempfile::tempdir().unwrap();
    let bin = dir.path().join("bin");
    std::fs::create_dir(&bin).unwrap();
    let sbatch = bin.join("sbatch");
    std::fs::write(&sbatch, FAKE_SBATCH).unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&sbatch, std::fs::Permissions::from_mode(0o755)).unwrap();
    let study = dir.path().join("study.toml");
    let text = std::fs::read_to_string(Path::new(ROOT).join("studies/thesis-meeting.toml"))
        .unwrap()
        .replace("runs = 2000", "runs = 30")
        .replace("worst_runs = 3", "worst_runs = 1");
    std::fs::write(&study, text).unwrap();
    let out = dir.path().join("out");
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let o = Command::new("bash")
        .arg(Path::new(ROOT).join("tools/cluster/slurm-array.sh"))
        .args([study.to_str().unwrap(), out.to_str().unwrap(), "3"])
        .env("PATH", path)
        .env("NARROWS", env!("CARGO_BIN_EXE_narrows"))
        .current_dir(ROOT)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    for i in 0..3 {
        assert!(
            out.join(format!("shards/shard-0000{i}-of-00003.parquet"))
                .exists()
        );
    }
    let (table, _) = narrows::study::table::Table::read_parquet(&out.join("runs.parquet")).unwrap();
    assert_eq!(table.i64s("run").unwrap(), (0..30).collect::<Vec<i64>>());
    assert!(out.join("summary.json").exists());
}

#[test]
fn the_kubernetes_pods_command_runs_the_shard_of_its_completion_index() {
    // The Indexed Job's container arguments, as the manifest gives them.
    let yaml = std::fs::read_to_string(Path::new(ROOT).join("tools/cluster/k8s-indexed-job.yaml"))
        .unwrap();
    let line = yaml
        .lines()
        .skip_while(|l| !l.contains("args: [\"--threads\""))
        .take(2)
        .collect::<String>();
    let args: Vec<String> = line
        .split('"')
        .skip(1)
        .step_by(2)
        .map(|s| s.replace("/out/", "out/"))
        .collect();
    assert!(args.contains(&"--shards".to_string()), "{args:?}");
    assert!(yaml.contains("completions: 200") && args.contains(&"200".to_string()));
    let dir = tempfile::tempdir().unwrap();
    let study = Path::new(ROOT).join("studies/thesis-meeting.toml");
    let mut argv: Vec<String> = args.clone();
    // The pod's working directory holds studies/; here the study is given by its path, the
    // output in a temporary directory.
    for a in argv.iter_mut() {
        if a == "studies/thesis-meeting.toml" {
            *a = study.display().to_string();
        }
    }
    let o = Command::new(env!("CARGO_BIN_EXE_narrows"))
        .args(&argv)
        .env("JOB_COMPLETION_INDEX", "7")
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let shard = dir
        .path()
        .join("out/thesis-meeting/shards/shard-00007-of-00200.parquet");
    let (t, _) = narrows::study::table::Table::read_parquet(&shard).unwrap();
    // 2,000 runs in 200 shards: shard 7 holds runs 70 to 79.
    assert_eq!(t.i64s("run").unwrap(), (70..80).collect::<Vec<i64>>());
    // The merge Job's command refuses the study while shards are missing.
    let m = narrows(&["merge", "out/thesis-meeting", "--summarise"], dir.path());
    assert_eq!(m.status.code(), Some(2), "{}", stderr(&m));
    assert!(
        stderr(&m).contains("missing shard 0, 1, 2"),
        "{}",
        stderr(&m)
    );
}
