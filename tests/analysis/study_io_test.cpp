// Study folders: the hand-written good study, the real fda-pinch recordings, every bad study of
// tests/data/bad/studies/ through ValidateStudy, path containment and the markers/leds writers.
#include "graspkit/analysis/study_io.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>

#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"

using namespace graspkit;
using namespace graspkit::analysis;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(GRASPKIT_SOURCE_DIR) / "tests" / "data";

fs::path TempDir(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("graspkit_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A study may be named by its folder or by its study.yaml (`grasp analyze s/study.yaml` was
// "not a study folder"); both read the same study, and anything else is left as given.
TEST(LoadStudy, TheStudyYamlNamesItsFolder) {
  const fs::path tiny = kData / "good" / "tiny";
  EXPECT_EQ(StudyFolderOf(tiny / "study.yaml"), tiny);
  EXPECT_EQ(StudyFolderOf(tiny), tiny);
  EXPECT_EQ(StudyFolderOf(tiny / "nonexistent" / "study.yaml"), tiny / "nonexistent" / "study.yaml");
  EXPECT_EQ(StudyFolderOf(tiny / "t01" / "trial.yaml"), tiny / "t01" / "trial.yaml");
  const Study a = LoadStudy(tiny), b = LoadStudy(tiny / "study.yaml");
  EXPECT_EQ(b.spec.folder, a.spec.folder);
  ASSERT_EQ(b.trials.size(), a.trials.size());
  for (std::size_t i = 0; i < a.trials.size(); ++i) EXPECT_EQ(b.trials[i].id, a.trials[i].id);
  EXPECT_EQ(ValidateStudyFolder(tiny / "study.yaml").problems, ValidateStudyFolder(tiny).problems);
  EXPECT_EQ(ValidateStudyFolder(tiny / "study.yaml").trials, a.trials.size());
}

TEST(LoadStudy, ReadsTheHandWrittenStudy) {
  const Study s = LoadStudy(kData / "good" / "tiny");
  EXPECT_EQ(s.spec.name, "tiny");
  EXPECT_EQ(s.spec.experiment, "contact_force");
  EXPECT_EQ(s.spec.object.mass_g, 230);
  EXPECT_EQ(s.spec.object.markers, (std::vector<std::string>{"o1", "o2", "o3"}));
  ASSERT_TRUE(s.spec.forces);
  EXPECT_EQ(s.spec.forces->rate_hz, 100);
  EXPECT_TRUE(s.spec.forces->thumb.raw_volts);
  EXPECT_EQ(s.spec.forces->thumb.scale_N_per_V, 2.0);
  EXPECT_EQ(s.spec.forces->thumb.offset_V, 0.5);
  ASSERT_EQ(s.spec.forces->table.size(), 2u);
  EXPECT_EQ(s.spec.forces->table[1].column, "load2_N");
  ASSERT_TRUE(s.spec.camera);
  EXPECT_EQ(s.spec.camera->fps, 10);
  EXPECT_EQ(*s.spec.camera->marker_spacing_mm, 20);
  EXPECT_EQ(s.spec.camera->spacing_between, (std::pair<std::string, std::string>{"o1", "o3"}));
  EXPECT_EQ(s.spec.camera->leds.at("index_object").x_px, 64);
  ASSERT_EQ(s.trials.size(), 2u);
  const TrialSpec& t1 = s.trials[0];
  EXPECT_EQ(t1.id, "t01");
  EXPECT_EQ(t1.subject, "S1");
  ASSERT_EQ(t1.condition.size(), 3u);
  EXPECT_EQ(t1.condition[0], (std::pair<std::string, std::string>{"speed", "fast"}));
  EXPECT_EQ(t1.condition[2], (std::pair<std::string, std::string>{"vision", "true"}));
  EXPECT_TRUE(t1.forces_csv && t1.markers_csv && t1.leds_csv);
  EXPECT_FALSE(t1.video);
  ASSERT_TRUE(s.trials[1].forces_csv);
  EXPECT_EQ(s.trials[1].forces_csv->filename(), "log 2.csv");
}

TEST(ReadForceLog, CalibratesRawVoltChannels) {
  const Study s = LoadStudy(kData / "good" / "tiny");
  const ForceLog log = ReadForceLog(s.spec, s.trials[0]);
  // 16 quiet samples (a few mN of noise, so `grasp analyze` finds a baseline), then a 0.1 s ramp.
  ASSERT_EQ(log.t_s.size(), 26u);
  EXPECT_FALSE(log.shared_finger_channel);
  EXPECT_EQ(log.rate_hz, 100);
  ASSERT_EQ(log.table_N.size(), 2u);
  // Row 1 as written: index_N 0.0019, thumb_V 0.4995 → (0.4995 − 0.5) · 2 = −0.001 N, loads as given.
  EXPECT_DOUBLE_EQ(log.index_N[0], 0.0019);
  EXPECT_NEAR(log.thumb_N[0], -0.001, 1e-12);
  EXPECT_DOUBLE_EQ(log.table_N[0][0], 0.9967);
  EXPECT_DOUBLE_EQ(log.table_N[1][0], 1.4964);
  for (std::size_t i = 0; i < 26; ++i) {
    EXPECT_DOUBLE_EQ(log.t_s[i], i / 100.0);
    const double ramp = i < 16 ? 0.0 : 0.1 * static_cast<double>(i - 15);
    EXPECT_NEAR(log.index_N[i], ramp, i < 16 ? 0.004 : 1e-12);
    // thumb_V = 0.5 + 0.05 k on the ramp  →  N = (V − 0.5) · 2 = 0.1 k
    EXPECT_NEAR(log.thumb_N[i], ramp, i < 16 ? 0.004 : 1e-12);
    EXPECT_NEAR(log.table_N[1][i], 1.5, 0.005);
  }
  // The Windows-style log (BOM, CRLF, quoted header, an extra quoted column, blank tail).
  const ForceLog l2 = ReadForceLog(s.spec, s.trials[1]);
  ASSERT_EQ(l2.t_s.size(), 27u);
  EXPECT_DOUBLE_EQ(l2.t_s[0], 0.34);
  EXPECT_DOUBLE_EQ(l2.t_s[26], 0.6);
  EXPECT_NEAR(l2.thumb_N[26], (1.5 - 0.5) * 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(l2.table_N[1][26], 1.2462);
}

TEST(ReadForceLog, NamesWhatIsMissing) {
  Study s = LoadStudy(kData / "good" / "tiny");
  TrialSpec no_forces = s.trials[0];
  no_forces.forces_csv.reset();
  try {
    ReadForceLog(s.spec, no_forces);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "files.forces");
  }
  s.spec.forces.reset();
  EXPECT_THROW(ReadForceLog(s.spec, s.trials[0]), InputError);
}

TEST(ReadForceLog, ThousandTrialsOfTwoThousandRowsReadQuickly) {
  // Not a timing assert (machines differ): it exercises the path other helpers use in batches and
  // prints the figure; the benchmark is bench/csv_parse_bench.
  const fs::path d = TempDir("many");
  ForcesSpec f;
  f.rate_hz = 200;
  f.index.column = "index_N";
  f.thumb.column = "thumb_N";
  f.table = {{"load1_N"}, {"load2_N"}, {"load3_N"}};
  CsvWriter w({"t_s", "index_N", "thumb_N", "load1_N", "load2_N", "load3_N"});
  for (int i = 0; i < 2000; ++i)
    w.Row().Add(i / 200.0).Add(0.001 * i + 0.123456).Add(0.002 * i).Add(1.25 + 1e-4 * i).Add(0.75).Add(1.0 / (i + 1));
  w.WriteAtomic(d / "forces.csv");
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t rows = 0;
  for (int k = 0; k < 1000; ++k) rows += ReadForceLog(f, d / "forces.csv").t_s.size();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(rows, 2000u * 1000u);
  std::printf("1000 trials x 2000 rows: %.3f s\n", s);
  fs::remove_all(d);
}

TEST(LoadStudy, RealFdaPinchMapsOneChannelToBothFingers) {
  const fs::path real = fs::path(GRASPKIT_SOURCE_DIR) / ".." / "shared" / "real" / "fda-pinch";
  if (!fs::exists(real)) GTEST_SKIP() << "no ../shared/real/fda-pinch";
  const Study s = LoadStudy(real);
  ASSERT_EQ(s.trials.size(), 20u);
  ASSERT_TRUE(s.spec.forces);
  EXPECT_EQ(s.spec.forces->rate_hz, 500);
  EXPECT_EQ(s.spec.forces->lowpass_hz, 50);
  EXPECT_EQ(s.trials[0].id, "rec01");
  EXPECT_EQ(s.trials[0].condition[0], (std::pair<std::string, std::string>{"record", "1"}));
  for (const auto& t : s.trials) {
    const ForceLog log = ReadForceLog(s.spec, t);
    EXPECT_TRUE(log.shared_finger_channel);
    EXPECT_EQ(log.t_s.size(), 151u) << t.id;
    EXPECT_EQ(log.index_N, log.thumb_N);
    EXPECT_NEAR(log.t_s.back() - log.t_s.front(), 0.300, 1e-9);
    EXPECT_TRUE(log.table_N.empty());
  }
  EXPECT_TRUE(ValidateStudy(real).empty());
}

TEST(ValidateStudy, GoodStudyHasNoProblems) {
  const StudyValidation v = ValidateStudyFolder(kData / "good" / "tiny");
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems[0]);
  EXPECT_EQ(v.trials, 2u);
  EXPECT_EQ(v.force_logs, 2u);
  EXPECT_EQ(v.marker_files, 1u);
  EXPECT_EQ(v.led_files, 1u);
}

struct BadStudy {
  const char* name;      // under tests/data/bad/studies/
  const char* expected;  // a line of the report, from the file name relative to the study on
  std::size_t problems;
};

const BadStudy kStudies[] = {
    {"yaml_syntax", "study.yaml:8:1: invalid YAML: end of map flow not found", 1},
    {"alias_bomb",
     "study.yaml: YAML document has 390 aliases, over the limit of 256 (alias bombs are refused)", 1},
    {"deep_nesting", "study.yaml:7: YAML nesting deeper than 64 levels is refused", 1},
    {"deep_block_nesting", "study.yaml:71: YAML nesting deeper than 64 levels is refused", 1},
    {"wrong_format", "study.yaml:1: format: expected grasp-study/1, got 'grasp-study/2'", 1},
    {"bad_experiment",
     "study.yaml:3: experiment: expected one of displacement | contact_force | finger_motion, got "
     "'contact-force'",
     1},
    {"missing_rate", "study.yaml:5: forces.rate_hz: missing; expected the sample rate in Hz", 1},
    {"rate_not_number", "study.yaml:5: forces.rate_hz: expected a finite number, got 'fast'", 1},
    {"raw_channel_no_scale",
     "study.yaml:6: forces.columns.thumb.scale_N_per_V: missing; expected the calibration in N/V", 1},
    // A load cell listed twice was summed twice; a finger's column as a load cell made its force
    // the object's weight.
    {"table_twice", "study.yaml:6: forces.columns.table[1]: 'load1_N' is listed twice (also table[0])", 1},
    {"table_is_finger",
     "study.yaml:12: forces.columns.table[1]: 'thumb_N' is already the thumb column; a load cell needs a "
     "column of "
     "its own",
     1},
    // 1e308 N/V overflowed to inf and was reported as a saturated channel, blaming the recording.
    {"raw_channel_huge_scale",
     "study.yaml:6: forces.columns.thumb.scale_N_per_V: expected a non-zero scale of at most 1e6 N/V in "
     "size, got "
     "1e+308",
     1},
    {"lowpass_above_nyquist",
     "study.yaml:7: forces.lowpass_hz: expected a cut-off below the Nyquist frequency rate_hz/2 = 50 Hz", 1},
    {"no_trials", ": trials: no trial folders (sub-folders holding a trial.yaml)", 1},
    {"no_study_yaml", "study.yaml: file not found or not a regular file", 1},
    {"trial_wrong_format", "t01/trial.yaml:1: format: expected grasp-trial/1, got 'grasp-trial/0'", 1},
    {"path_escape",
     "t01/trial.yaml:3: files.forces: path '../../../secret.csv' escapes its folder ('..' is not allowed)",
     1},
    {"absolute_path", "t01/trial.yaml:3: files.forces: absolute path '/etc/passwd' is not allowed", 1},
    {"named_file_missing", "t01/trial.yaml:3: files.forces: 'log.csv' not found in the trial folder", 1},
    {"unknown_file_kind",
     "t01/trial.yaml:3: files.audio: unknown data file kind; expected forces | video | markers | leds", 1},
    {"no_data", "t01/trial.yaml: files: trial has no data: expected forces.csv, video.* or markers.csv", 1},
    {"forces_without_section", "study.yaml: forces: missing; expected a forces: section (rate_hz, columns)",
     1},
    {"forces_missing_column",
     "t01/forces.csv:1: thumb_V: missing column; the header has: t_s, index_N, thumb_N", 1},
    {"nested_condition",
     "t01/trial.yaml:3: condition.speed: expected a single value (text, number or true/false)", 1},
    {"scale_unknown_marker",
     "study.yaml:9: camera.scale.between: marker 'o9' is not one of the object markers", 1},
    {"markers_unknown_name",
     "t01/markers.csv: marker: 'thumb_tip' (study.yaml camera.markers.thumb) has no row; the file names: "
     "index_dip, index_mcp, index_pip, index_tip, thumb_ip, thumb_mcp, thumbtip",
     1},
    {"leds_missing_name",
     "t01/leds.csv: led: 'thumb_object' (study.yaml camera.leds) has no row; the file names: index_object, "
     "object_table",
     1},
    // As `grasp analyze` refuses it: validate passed a record analyze then failed for its length.
    {"short_record",
     "t01/forces.csv: t_s: record has 11 samples; at least 16 are needed for a baseline and a contact", 1},
    {"many_problems", "t02/markers.csv:3:11: row has 5 cells; the header has 6", 5},
};

// One test over the whole table (not one ctest process per study: the suite runs twice in CI).
TEST(ValidateStudy, EveryBadStudyProblemIsOneLineNamingFileLineAndField) {
  for (const BadStudy& c : kStudies) {
    SCOPED_TRACE(c.name);
    const fs::path dir = kData / "bad" / "studies" / c.name;
    const auto problems = ValidateStudy(dir);
    ASSERT_EQ(problems.size(), c.problems) << (problems.empty() ? "" : problems[0]);
    bool found = false;
    for (const auto& p : problems) {
      EXPECT_EQ(p.find('\n'), std::string::npos);
      EXPECT_EQ(p.rfind(dir.string(), 0), 0u) << p;
      if (p.find(c.expected) != std::string::npos) found = true;
    }
    EXPECT_TRUE(found) << "no line contains: " << c.expected << "\nfirst: " << problems[0];
    // LoadStudy throws the first study.yaml problem; a trial.yaml problem is carried by its trial
    // (load_error), which then fails alone (data-file problems show only when the data is read).
    const std::string n = c.name;
    if (n != "many_problems" && n != "forces_missing_column" && n != "no_data" &&
        n != "forces_without_section" && n != "markers_unknown_name" && n != "leds_missing_name" &&
        n != "short_record") {
      try {
        const Study s = LoadStudy(dir);
        int carried = 0;
        for (const auto& t : s.trials)
          carried += !t.load_error.empty() &&
                     std::find(problems.begin(), problems.end(), t.load_error) != problems.end();
        EXPECT_GE(carried, 1) << n << ": loaded, and no trial carries one of the problems";
      } catch (const InputError& e) {
        EXPECT_NE(std::find(problems.begin(), problems.end(), std::string(e.what())), problems.end())
            << n << ": threw what validate did not say: " << e.what();
      }
    }
  }
}

// A leds.csv that cannot be read hid the marker names' problem of the same trial: validate showed
// one, and the second only once the first was fixed.
TEST(ValidateStudy, ABadLedsCsvDoesNotHideTheMarkersProblem) {
  const fs::path d = TempDir("leds_and_markers");
  fs::copy(kData / "good" / "tiny", d, fs::copy_options::recursive);
  WriteFileAtomic(d / "t01" / "leds.csv", "frame,t_s,led,on\n0,0,object_table,2\n");
  WriteFileAtomic(d / "t01" / "markers.csv", "frame,t_s,marker,x_px,y_px,quality\n");
  const auto p = ValidateStudy(d);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], (d / "t01" / "leds.csv").string() + ":2: on: expected 0 or 1, got 2");
  EXPECT_EQ(p[1], (d / "t01" / "markers.csv").string() +
                      ": marker: 'o1' (study.yaml object markers), 'o2' (study.yaml object markers), 'o3' "
                      "(study.yaml object markers) have no row; the file names: none");
  // Nor a markers.csv missing a name the leds.csv's missing name (only the first problem was said).
  WriteFileAtomic(d / "t01" / "markers.csv",
                  "frame,t_s,marker,x_px,y_px,quality\n0,0,o1,1,2,1\n0,0,o2,5,2,1\n");
  WriteFileAtomic(d / "t01" / "leds.csv", "frame,t_s,led,on\n0,0,object_table,1\n0,0,index_object,0\n");
  const auto q = ValidateStudy(d);
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q[0], (d / "t01" / "markers.csv").string() +
                      ": marker: 'o3' (study.yaml object markers) has no row; the file names: o1, o2");
  EXPECT_EQ(
      q[1].rfind(
          (d / "t01" / "leds.csv").string() + ": led: 'thumb_object' (study.yaml camera.leds) has no row", 0),
      0u)
      << q[1];
  fs::remove_all(d);
}

TEST(ValidateStudy, ManyProblemsAreAllListed) {
  const fs::path dir = kData / "bad" / "studies" / "many_problems";
  const auto p = ValidateStudy(dir);
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[0], (dir / "t01" / "forces.csv").string() + ":5:1: t_s: expected a number, got '0.03x'");
  EXPECT_NE(p[1].find("t02/forces.csv:3: t_s: sample rate is 100 Hz (median spacing 0.01 s); study.yaml forces.rate_hz is 200 Hz"),
            std::string::npos);
  EXPECT_NE(p[3].find("t03/trial.yaml:2: subject: expected a text value"), std::string::npos);
}

TEST(ReadTrial, RefusesASymlinkOutOfTheFolderAndFindsVideoByStem) {
  const fs::path d = TempDir("trial");
  WriteFileAtomic(d / "outside.csv", "t_s,index_N,thumb_N\n0,1,2\n0.01,1,2\n");
  fs::create_directories(d / "t1");
  WriteFileAtomic(d / "t1" / "trial.yaml", "format: grasp-trial/1\n");
  fs::create_symlink(d / "outside.csv", d / "t1" / "forces.csv");
  try {
    ReadTrial(d / "t1");
    FAIL() << "symlink out of the trial folder accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("resolves outside the trial folder"), std::string::npos) << e.what();
  }
  fs::remove(d / "t1" / "forces.csv");
  WriteFileAtomic(d / "t1" / "video.webm", "x");
  EXPECT_EQ(ReadTrial(d / "t1").video->filename(), "video.webm");
  WriteFileAtomic(d / "t1" / "video.mkv", "x");
  EXPECT_THROW(ReadTrial(d / "t1"), InputError);  // two candidates: must be named
  WriteFileAtomic(d / "t1" / "trial.yaml", "format: grasp-trial/1\nfiles: {video: video.mkv}\nvideo_offset_s: 0.25\n");
  const TrialSpec t = ReadTrial(d / "t1");
  EXPECT_EQ(t.video->filename(), "video.mkv");
  EXPECT_EQ(t.video_offset_s, 0.25);
  // Not a video: validate says so.
  WriteFileAtomic(d / "study.yaml", "format: grasp-study/1\nexperiment: displacement\n");
  const auto p = ValidateStudy(d);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("video.mkv: cannot be opened as a video"), std::string::npos) << p[0];
  fs::remove_all(d);
}

// A data file that is there but cannot be read — a folder, a broken link, a link loop — is a
// problem naming it; it was taken for an absent file and the trial analysed without it.
TEST(ReadTrial, ADataFileThatCannotBeReadIsAProblemNotAnAbsentFile) {
  const fs::path d = TempDir("unreadable");
  WriteFileAtomic(d / "study.yaml", "format: grasp-study/1\nexperiment: displacement\n");
  for (const char* t : {"t1", "t2", "t3", "t4"}) {
    fs::create_directories(d / t);
    WriteFileAtomic(d / t / "trial.yaml", "format: grasp-trial/1\n");
  }
  fs::create_directories(d / "t1" / "forces.csv");
  fs::create_symlink("missing.csv", d / "t2" / "forces.csv");
  fs::create_symlink("markers.csv", d / "t3" / "markers.csv");  // itself: a loop
  fs::create_directories(d / "t4" / "video.avi");
  fs::create_directories(d / "t5" / "trial.yaml");  // the trial was dropped in silence
  const auto p = ValidateStudy(d);  // each trial also has no data it can read: said too
  std::string all;
  for (const auto& line : p) all += line + "\n";
  for (const std::string& want :
       {(d / "t1" / "forces.csv").string() + ": is a folder, not a data file",
        (d / "t2" / "forces.csv").string() + ": cannot be read: a broken link or a link loop",
        (d / "t3" / "markers.csv").string() + ": cannot be read: a broken link or a link loop",
        (d / "t4" / "video.avi").string() + ": is a folder, not a data file",
        (d / "t5" / "trial.yaml").string() + ": file not found or not a regular file"})
    EXPECT_NE(all.find(want + "\n"), std::string::npos) << want << " not in:\n" << all;
  // Loading, each trial carries its own problem (and the analysis fails it alone).
  const Study s = LoadStudy(d);
  ASSERT_EQ(s.trials.size(), 5u);
  EXPECT_EQ(s.trials[0].load_error, (d / "t1" / "forces.csv").string() + ": is a folder, not a data file");
  EXPECT_EQ(s.trials[4].load_error,
            (d / "t5" / "trial.yaml").string() + ": file not found or not a regular file");
  fs::remove_all(d);
}

// A trial.yaml text with a control character is refused at its line: a subject with a line break
// made a trials.csv that `report` and `merge` could not read back. Commas and quotes are fine.
TEST(ReadTrial, ControlCharactersInTextsAreRefused) {
  const fs::path d = TempDir("ctrl");
  fs::create_directories(d / "t1");
  // The trial read from this trial.yaml text: its error message after the file name, or "(read)".
  auto error_of = [&](const std::string& yaml) -> std::string {
    WriteFileAtomic(d / "t1" / "trial.yaml", "format: grasp-trial/1\n" + yaml);
    try {
      ReadTrial(d / "t1");
    } catch (const InputError& e) {
      return std::string(e.what()).substr((d / "t1" / "trial.yaml").string().size());
    }
    return "(read)";
  };
  EXPECT_EQ(error_of("subject: \"S1,x\\\"y\\nz\"\n"),
            ":2: subject: control character (code 10) in the text; expected one printable line");
  EXPECT_EQ(error_of("condition: {speed: \"fast\\t\"}\n"),
            ":2: condition.speed: control character (code 9) in the text; expected one printable line");
  // A condition key names a trials.csv column: none may be empty (commas and quotes are quoted).
  EXPECT_EQ(error_of("condition: {\"\": 1}\n"),
            ":2: condition: a condition key must not be empty (it names a trials.csv column)");
  EXPECT_EQ(error_of("condition: {\"a,b\": 1, \"q\\\"x\": 2}\n"), "(read)");
  EXPECT_EQ(error_of("subject: \"S1,x\\\"y\"\n"), "(read)");
  EXPECT_EQ(ReadTrial(d / "t1").subject, "S1,x\"y");
  // A video offset beyond a day is no offset of one session's clocks (1e300 was taken).
  EXPECT_EQ(error_of("video_offset_s: 1e300\n"),
            ":2: video_offset_s: must be within ±86400 s (a day) of the force clock, got 1e+300");
  fs::remove_all(d);
}

TEST(MarkersAndLeds, RoundTripExactly) {
  const fs::path d = TempDir("markers");
  MarkerTable m;
  for (int f = 0; f < 5; ++f)
    for (const char* name : {"o1", "index_tip", "a,b \"q\""}) {
      if (f == 3 && std::string(name) == "o1") continue;  // a missing marker has no row
      m.frame.push_back(f);
      m.t_s.push_back(f / 30.0);
      m.marker.push_back(name);
      m.x_px.push_back(100.0 / 3.0 + f);
      m.y_px.push_back(-1e-7 * f);
      m.quality.push_back(0.1 * f);
    }
  WriteMarkers(d / "out" / "markers.csv", m);
  const MarkerTable r = ReadMarkers(d / "out" / "markers.csv");
  EXPECT_EQ(r.frame, m.frame);
  EXPECT_EQ(r.t_s, m.t_s);
  EXPECT_EQ(r.marker, m.marker);
  EXPECT_EQ(r.x_px, m.x_px);
  EXPECT_EQ(r.y_px, m.y_px);
  EXPECT_EQ(r.quality, m.quality);

  LedTable l;
  for (int f = 0; f < 4; ++f)
    for (const char* name : {"object_table", "index_object"}) {
      l.frame.push_back(f);
      l.t_s.push_back(f / 30.0);
      l.led.push_back(name);
      l.on.push_back(f >= 2);
    }
  WriteLeds(d / "leds.csv", l);
  const LedTable lr = ReadLeds(d / "leds.csv");
  EXPECT_EQ(lr.frame, l.frame);
  EXPECT_EQ(lr.t_s, l.t_s);
  EXPECT_EQ(lr.led, l.led);
  EXPECT_EQ(lr.on, l.on);

  // An empty table is a valid file (no markers found) and round-trips too.
  WriteMarkers(d / "empty.csv", MarkerTable{});
  EXPECT_EQ(ReadMarkers(d / "empty.csv").frame.size(), 0u);
  m.x_px[0] = std::nan("");
  EXPECT_THROW(WriteMarkers(d / "nan.csv", m), std::invalid_argument);
  m.x_px.pop_back();
  EXPECT_THROW(WriteMarkers(d / "short.csv", m), std::invalid_argument);
  fs::remove_all(d);
}

}  // namespace
