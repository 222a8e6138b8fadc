// wavetank-cli: the command-line program (CLI11 kept to this one file).
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/cli/commands.hpp"
#include "app/view/view.hpp"
#include "io/interrupt.hpp"
#include "io/provenance.hpp"

namespace {

// The scene argument and --set of every command that reads a scene.
void add_scene(CLI::App* a, std::string& scene, std::vector<std::string>& set, const std::string& set_help) {
  a->add_option("scene", scene, "scene TOML file")->required();
  a->add_option("--set", set, set_help);
}

// --out and --force of every command that writes a result directory.
void add_result_out(CLI::App* a, std::string& out, bool& force) {
  a->add_option("--out", out, "result directory (a new path, or a wavetank result to replace with --force)")
      ->required();
  a->add_flag("--force", force, "replace an existing wavetank result at --out (never anything else)");
}

// --quiet and --max-output of every command that runs a scene into results.
void add_run_limits(CLI::App* a, bool& quiet, const std::string& quiet_help, std::string& max_output,
                    const std::string& max_help) {
  a->add_flag("--quiet", quiet, quiet_help);
  a->add_option("--max-output", max_output, max_help)->capture_default_str();
}

// The result directory every command that reads one back takes.
void add_result_in(CLI::App* a, std::string& result) {
  a->add_option("result", result, "result directory (with positions.npy)")->required();
}

const char* const kQuietHelp = "no progress line (there is none when stderr is not a terminal)";

}  // namespace

int main(int argc, char** argv) {
  using namespace wavetank;
  set_command_line(argc, argv);
  CLI::App app{"wavetank: a numerical wave tank around the spring-mass water surface"};
  app.require_subcommand(1);

  SimulateArgs sim;
  auto* s = app.add_subcommand("simulate", "run a scene with an integrator and write a result directory");
  add_scene(s, sim.scene, sim.set, "override a scene key: key=value (repeatable), e.g. --set model.c=10");
  s->add_option("--integrator", sim.integrator, "integrator name (see `wavetank integrators`)");
  s->add_option("--dt", sim.dt, "time step (fixed-step methods; step hint for adaptive ones)");
  s->add_option("--rtol", sim.rtol, "relative tolerance (adaptive methods)");
  s->add_option("--atol", sim.atol, "absolute tolerance (adaptive methods)");
  add_result_out(s, sim.out, sim.force);
  add_run_limits(s, sim.quiet, kQuietHelp, sim.max_output,
                 "refuse a run whose files would exceed SIZE (estimated from the scene; e.g. 500MB, 10GiB)");

  std::string vscene;
  std::vector<std::string> vset;
  auto* v = app.add_subcommand("validate", "check a scene and print it fully resolved (JSON)");
  add_scene(v, vscene, vset, "override a scene key: key=value");

  ReferenceArgs ref;
  auto* r = app.add_subcommand("reference", "compute an exact/spectral reference for a scene (same result format)");
  add_scene(r, ref.scene, ref.set, "override a scene key: key=value (repeatable)");
  r->add_option("--kind", ref.kind, "lattice | scheme | membrane | water | ocean");
  add_result_out(r, ref.out, ref.force);
  r->add_option("--metres-per-h", ref.metres_per_h, "water/ocean: metres per grid step h");
  r->add_option("--seconds-per-unit", ref.seconds_per_unit,
                "water/ocean: seconds per scene time unit (water: 0 = match the lattice)");
  r->add_option("--depth", ref.depth_m, "water/ocean: depth in metres (default: the scene's bathymetry.depth)");
  r->add_option("--match-wavelength", ref.match_wavelength_h, "water: wavelength (in h) where time is matched");
  r->add_option("--spectrum", ref.spectrum, "ocean: phillips | jonswap");
  r->add_option("--wind-speed", ref.wind_speed, "ocean: wind speed U10 in m/s");
  r->add_option("--wind-dir", ref.wind_dir_deg, "ocean: wind direction in degrees from +x");
  r->add_option("--fetch", ref.fetch_m, "ocean (jonswap): fetch in metres");
  r->add_option("--seed", ref.seed, "ocean: random seed (std::mt19937_64)")->check(CLI::NonNegativeNumber);
  add_run_limits(r, ref.quiet, "no progress line", ref.max_output, "refuse a reference whose files would exceed SIZE");

  std::string ca, cb, cout_csv;
  bool cforce = false;
  auto* c = app.add_subcommand("compare", "per-snapshot error norms of RESULT_A against RESULT_B");
  c->add_option("result_a", ca, "result directory A")->required();
  c->add_option("result_b", cb, "result directory B (the reference)")->required();
  c->add_option("--out", cout_csv, "also write the table as CSV (a new file, or a table written by compare to "
                                   "replace with --force)");
  c->add_flag("--force", cforce, "replace an existing --out table written by compare (never anything else)");

  std::string mresult, mout;
  long msnap = 0;
  bool mascii = false, mforce = false;
  auto* me = app.add_subcommand("mesh", "export a snapshot of a result directory as a PLY triangle mesh");
  add_result_in(me, mresult);
  me->add_option("--snapshot", msnap, "snapshot index (see snapshots.csv)");
  me->add_option("--out", mout, "PLY file (a new path, or a PLY written by wavetank to replace with --force)")
      ->required();
  me->add_flag("--force", mforce, "replace an existing PLY file written by wavetank (never anything else)");
  me->add_flag("--ascii", mascii, "ASCII PLY (default binary little-endian)");

  ExportArgs ex;
  auto* xp = app.add_subcommand("export", "a result's surface for ParaView (XDMF + HDF5) or Blender (glTF .glb)");
  add_result_in(xp, ex.result);
  xp->add_option("--xdmf", ex.xdmf, "OUT.xdmf (+ OUT.h5 beside it): every snapshot as an animated mesh");
  xp->add_option("--glb", ex.glb, "OUT.glb: binary glTF 2.0, the snapshots as morph targets with an animation");
  xp->add_option("--snapshot", ex.snapshot, "only this snapshot (see snapshots.csv)");
  xp->add_flag("--force", ex.force, "replace files written by wavetank at the outputs (never anything else)");

  RenderArgs rd;
  auto* rn = app.add_subcommand("render", "every snapshot of a result drawn off-screen and encoded by ffmpeg");
  add_result_in(rn, rd.result);
  rn->add_option("--mp4", rd.mp4, "OUT.mp4 (a new path, or a video written by wavetank to replace with --force)")
      ->required();
  rn->add_option("--fps", rd.fps, "snapshots per second of video")->capture_default_str();
  rn->add_option("--width", rd.width, "frame width, pixels (even)")->capture_default_str();
  rn->add_option("--height", rd.height, "frame height, pixels (even)")->capture_default_str();
  rn->add_flag("--force", rd.force, "replace an existing video written by wavetank (never anything else)");

  bool ijson = false;
  auto* il = app.add_subcommand("integrators", "list the registered integrators");
  il->add_flag("--json", ijson, "machine-readable");

  bool mjson = false;
  auto* ml = app.add_subcommand("models", "list the registered models (model.kind) and what each supports");
  ml->add_flag("--json", mjson, "machine-readable");

  std::string kcheck, kupdate;
  auto* kl = app.add_subcommand("keys", "print every scene key (name, type, default, allowed, meaning) as Markdown");
  kl->add_option("--check", kcheck, "fail when FILE's generated key table differs from the declarations");
  kl->add_option("--update", kupdate, "rewrite FILE's generated key table section (between its markers)");

  AdviseArgs adv;
  auto* ad = app.add_subcommand("advise", "which model a scene needs: each model's support, predicted error against "
                                          "exact water, measured cost, and the cheapest that meets --error");
  add_scene(ad, adv.scene, adv.set, "override a scene key: key=value (repeatable)");
  ad->add_option("--error", adv.error, "the relative l2 error to meet (default 0.05)");
  ad->add_option("--results", adv.results_root, "repository whose results/ hold the measured costs");
  ad->add_flag("--json", adv.json, "machine-readable");

  ViewArgs view;
  auto* vw = app.add_subcommand("view", "run a scene live in a window (GLFW + OpenGL); keys in the title/--help");
  add_scene(vw, view.scene, view.set, "override a scene key: key=value");
  vw->add_option("--width", view.width, "window width, pixels");
  vw->add_option("--height", view.height, "window height, pixels");
  vw->add_option("--tau", view.tau_px, "adaptive triangulation error bound, pixels");
  bool no_overlay = false;
  vw->add_flag("--no-overlay", no_overlay, "no on-screen text (it is also in the title bar)");
  vw->add_option("--frames", view.frames, "scripted: one step per frame, quit after N frames");
  vw->add_option("--click", view.click, "scripted: click at pixel X,Y")->delimiter(',')->expected(2);
  vw->add_option("--click-frame", view.click_frame, "scripted: frame of the click");
  vw->add_option("--screenshot", view.screenshot, "scripted: PNG of the last frame (a new file, or one written by "
                                                   "wavetank to replace with --force)");
  vw->add_flag("--force", view.force, "replace an existing --screenshot PNG written by wavetank (never anything else)");
  vw->footer("keys: space pause, S step, R reset, A adaptive, W wireframe, B boundary kind, +/- bound, Esc quit");

  SweepArgs sw;
  auto* swp = app.add_subcommand("sweep", "run a sweep file's runs (a base scene x axes of keys) into DIR/runs/ID, "
                                          "locally, in shards or as a Slurm job array; --merge DIR tabulates them");
  swp->add_option("sweep", sw.file, "sweep TOML file (docs/sweeps.md)");
  swp->add_option("--out", sw.out, "the sweep's directory (new, or this sweep's: completed runs are skipped)");
  swp->add_option("--jobs", sw.jobs, "runs at once, each its own process (default 1)");
  swp->add_option("--threads", sw.threads, "OpenMP threads of each run (default 1: runs in parallel, not threads)");
  swp->add_option("--shard", sw.shard, "run one slice: i/n takes the runs whose index is i modulo n (0 <= i < n)");
  swp->add_flag("--slurm", sw.slurm, "write DIR/sweep.sbatch, a Slurm job array of the shards, instead of running");
  swp->add_option("--shards", sw.shards, "--slurm: number of shards (default: one per run)");
  swp->add_option("--sbatch", sw.sbatch, "--slurm: an extra #SBATCH line, e.g. --sbatch=--partition=debug");
  swp->add_option("--merge", sw.merge, "tabulate DIR's runs (meta, series figures, errors) into DIR/merged.csv");
  swp->add_flag("--list", sw.list, "validate every run and print its id and axis values; run nothing");
  add_run_limits(swp, sw.quiet, kQuietHelp, sw.max_output, "refuse a run whose files would exceed SIZE");
  swp->add_option("--run-one", sw.run_one, "run one run by id (how --jobs starts each run)")->group("");

  auto dispatch = [&]() -> int {
    if (s->parsed()) return cmd_simulate(sim);
    if (v->parsed()) return cmd_validate(vscene, vset);
    if (il->parsed()) return cmd_integrators(ijson);
    if (ml->parsed()) return cmd_models(mjson);
    if (kl->parsed()) return cmd_keys(kcheck, kupdate);
    if (me->parsed()) return cmd_mesh(mresult, msnap, mout, mascii, mforce);
    if (xp->parsed()) return cmd_export(ex);
    if (rn->parsed()) return cmd_render(rd);
    if (vw->parsed()) {
      view.overlay = !no_overlay;
      return cmd_view(view);
    }
    if (ad->parsed()) return cmd_advise(adv);
    if (r->parsed()) return cmd_reference(ref);
    if (c->parsed()) return cmd_compare(ca, cb, cout_csv, cforce);
    if (swp->parsed()) return cmd_sweep(sw);
    return 2;
  };
  if (argc > 1 && argv[1][0] != '-') {  // CLI11 would only say "A subcommand is required"
    std::string names;
    bool known = false;
    for (const auto* sub : app.get_subcommands({})) {
      names += (names.empty() ? "" : ", ") + sub->get_name();
      known = known || sub->get_name() == argv[1];
    }
    if (!known) {
      std::cerr << "wavetank: unknown command '" << argv[1] << "'; commands: " << names << "\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    return dispatch();
  } catch (const io::Interrupted& e) {  // SIGINT/SIGTERM noticed outside a run (io/interrupt.hpp)
    std::cerr << "wavetank: " << e.what() << "; nothing written\n";
    return e.exit_status();
  }
}
