// The pipeline in-process on loopback: a synthesised RS-16 + CAN recording sent over UDP and the test-only
// unix: CAN input, garbage datagrams, a silent CAN bus, the DaemonService calls.
#include "daemon/runtime/pipeline.h"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <future>
#include <thread>

#include <gtest/gtest.h>
#include <spdlog/sinks/null_sink.h>

#include "daemon/config/daemon_config_loader.h"
#include "daemon/state/slam_state_codec.h"
#include "daemon/state/slam_state_file.h"
#include "tests/daemon/runtime/loopback_sender.h"
#include "tests/daemon/runtime/test_recording.h"

namespace wsdf::runtime {
namespace {

class PipelineTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::TestDirectory("pipeline");
    std::string error;
    ASSERT_TRUE(recording_.Make(dir_, 20, &error)) << error;
    ASSERT_TRUE(sender_.Load(recording_.pcap, recording_.candump, &error)) << error;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  DaemonConfig Config(bool can_enabled, bool lidar_clock = false, const std::string& load_state = "",
                      const std::string& extra_yaml = "") {
    const std::string yaml =
        "state: {directory: " + (dir_ / "state").string() + ", load_state: '" + load_state +
        "'}\n"
        "lidar: {bind_address: 127.0.0.1, msop_port: " +
        std::to_string(test::TestPort(0)) + ", difop_port: " + std::to_string(test::TestPort(1)) +
        (lidar_clock ? ", time_source: packet" : "") +
        "}\n"
        "projection: {mode: ring_selection, rings: [7, 8], beams: 720, max_range_m: 81.0}\n"
        "can: {enabled: " +
        (can_enabled ? "true" : "false") + ", config_file: " + WSDF_SOURCE_DIR +
        "/config/can/example.yaml, interface: 'unix:" + (dir_ / "can.sock").string() + "'" +
        // Silence is judged by wall clock: generous, so that a slow build (-O0 + ASan, ~10-20x slower)
        // that works off its queue long after the last CAN frame still sees the bus as delivering. The
        // silent-bus test sends no CAN frame at all, which is silent whatever the timeout.
        ", silent_timeout_s: 600.0" +
        (lidar_clock ? ", stamp_clock: lidar, clock_fit: {min_span_s: 0.2}" : "") +
        "}\n"
        "runtime: {front_end_priority: 0, lock_memory: false}\n" +
        extra_yaml;
    std::vector<std::string> errors;
    std::optional<DaemonConfig> config = ParseDaemonConfig(yaml, dir_, &errors);
    EXPECT_TRUE(config) << errors.front();
    return config.value_or(DaemonConfig{});
  }

  static std::shared_ptr<spdlog::logger> Logger() {
    return std::make_shared<spdlog::logger>("test", std::make_shared<spdlog::sinks::null_sink_mt>());
  }

  /// Sends the recording at 2x and waits until the pipeline has consumed all of it (every datagram
  /// received, every queued event processed, no frame waiting for odometry): speed-independent, so that
  /// the tests also hold under ASan. `extra_udp` datagrams (garbage) were sent before.
  void SendRecording(const Pipeline& pipeline, bool with_can, std::uint64_t extra_udp = 0,
                     std::uint64_t extra_can = 0) {
    const std::size_t sent =
        sender_.Send(2.0, test::TestPort(0), test::TestPort(1), with_can ? (dir_ / "can.sock").string() : "");
    const std::uint64_t udp = sender_.lidar_datagrams() + extra_udp;
    const std::uint64_t can = sent - sender_.lidar_datagrams() + extra_can;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    nlohmann::json status;
    while (std::chrono::steady_clock::now() < deadline) {
      status = pipeline.Status();
      const nlohmann::json& queue = status["queues"]["sensor"];
      if (status["lidar"]["datagrams"].get<std::uint64_t>() >= udp &&
          status["can"]["frames"].get<std::uint64_t>() +
                  status["can"]["rejected_datagrams"].get<std::uint64_t>() >=
              can &&
          queue["processed"] == queue["pushed"] && queue["frames_waiting_for_odometry"] == 0)
        return;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ADD_FAILURE() << "the pipeline did not consume the recording within 120 s: " << status.dump(2);
  }

  static daemon::ServiceReply Call(const std::function<void(daemon::ReplyCallback)>& call) {
    std::promise<daemon::ServiceReply> reply;
    call([&reply](daemon::ServiceReply r) { reply.set_value(std::move(r)); });
    return reply.get_future().get();
  }

  std::filesystem::path dir_;
  test::TestRecording recording_;
  test::LoopbackSender sender_;
};

TEST_F(PipelineTest, LidarAndCanGivePosesAndServeTheDaemonService) {
  Pipeline pipeline(Config(true), Logger());
  ASSERT_EQ(pipeline.Start(), "");
  EXPECT_FALSE(pipeline.LatestPose());
  EXPECT_FALSE(Call([&](daemon::ReplyCallback done) { pipeline.SetPose(1, 2, 0, done); }).ok);
  SendRecording(pipeline, true);
  pipeline.UpdateRates();
  const nlohmann::json status = pipeline.Status();
  std::printf("%s\n", pipeline.StatusLine().c_str());
  EXPECT_EQ(status["mode"], "lidar_and_can") << status.dump(2);
  EXPECT_GE(status["front_end"]["scans"].get<int>(), 30) << status.dump(2);
  EXPECT_EQ(status["can"]["lidar_only_scans"].get<int>(), 0) << status.dump(2);
  EXPECT_EQ(status["queues"]["sensor"]["dropped"].get<int>(), 0);
  EXPECT_GT(status["latency"]["samples"].get<int>(), 0);
  const std::optional<daemon::PoseMessage> pose = pipeline.LatestPose();
  ASSERT_TRUE(pose);
  EXPECT_GE(pose->seq, 30u);
  // The SLAM back-end on its worker (it catches up asynchronously; its counts are checked after Stop).
  const nlohmann::json& back_end = status["back_end"];
  EXPECT_EQ(status["queues"]["back_end"]["dropped"].get<int>(), 0);
  EXPECT_FALSE(back_end["final_optimization_done"].get<bool>());
  EXPECT_EQ(pose->state, daemon::TrackingState::kTracking);
  EXPECT_GT(pose->match_score, 0.5);

  const daemon::ServiceReply relocalise =
      Call([&](daemon::ReplyCallback done) { pipeline.Relocalise(done); });
  EXPECT_FALSE(relocalise.ok);
  EXPECT_EQ(relocalise.error, "relocalisation not available: no saved map loaded (state.load_state)");
  EXPECT_TRUE(Call([&](daemon::ReplyCallback done) { pipeline.SetPose(10.0, -5.0, 1.0, done); }).ok);
  const daemon::ServiceReply saved = Call([&](daemon::ReplyCallback done) { pipeline.SaveMap("lab", done); });
  ASSERT_TRUE(saved.ok) << saved.error;
  EXPECT_GE(saved.details["poses"].get<int>(), 30) << saved.details.dump();
  EXPECT_TRUE(saved.details.contains("submaps")) << saved.details.dump();
  for (const char* file : {"lab.pgm", "lab.yaml", "lab.png", "lab.tum"})
    EXPECT_TRUE(std::filesystem::exists(dir_ / "state" / file)) << file;
  // While mapping the state holds every submap so far, the active ones as copies rebuilt from their scans.
  EXPECT_EQ(saved.details["state_file"], "lab.wsdfstate") << saved.details.dump();
  EXPECT_TRUE(pipeline.Stop());
  EXPECT_TRUE(std::filesystem::exists(dir_ / "state" / "last.pgm"));
  // ... and the whole SLAM state beside it, a file that loads.
  SlamState state;
  std::string error;
  ASSERT_TRUE(LoadSlamStateFile(dir_ / "state" / "last.wsdfstate", FrontEndOptions{}, &state, &error))
      << error;
  EXPECT_GE(state.submaps.size(), 1u);
  EXPECT_EQ(state.nodes.size(), status["front_end"]["inserted"].get<std::size_t>());
  // Stop ran the back-end's final optimisation before the final save.
  const nlohmann::json after = pipeline.Status()["back_end"];
  EXPECT_TRUE(after["final_optimization_done"].get<bool>()) << after.dump(2);
  EXPECT_GE(after["optimizations"].get<int>(), 1) << after.dump(2);
  EXPECT_GE(after["submaps"].get<int>(), 1) << after.dump(2);
  EXPECT_EQ(after["nodes"], status["front_end"]["inserted"]) << after.dump(2);
}

TEST_F(PipelineTest, ASaveWhileMappingHoldsExactCopiesOfTheActiveSubmaps) {
  // Submaps of 8 scans: some finish during the recording, and the two active ones at the end share scans
  // with the newest finished one (each scan goes into both active submaps).
  Pipeline pipeline(Config(true, false, "", "slam: {scans_per_submap: 8}\n"), Logger());
  ASSERT_EQ(pipeline.Start(), "");
  SendRecording(pipeline, true);
  const daemon::ServiceReply saved = Call([&](daemon::ReplyCallback done) { pipeline.SaveMap("mid", done); });
  ASSERT_TRUE(saved.ok) << saved.error;
  EXPECT_EQ(saved.details["state_file"], "mid.wsdfstate") << saved.details.dump();
  EXPECT_GE(saved.details["submaps"].get<int>(), 1) << "no finished submap: " << saved.details.dump();
  EXPECT_TRUE(pipeline.Stop());
  SlamState mid, last;
  std::string error;
  ASSERT_TRUE(LoadSlamStateFile(dir_ / "state" / "mid.wsdfstate", FrontEndOptions{}, &mid, &error)) << error;
  ASSERT_TRUE(LoadSlamStateFile(dir_ / "state" / "last.wsdfstate", FrontEndOptions{}, &last, &error))
      << error;
  // No scan came between the two saves, so the copies of the active submaps in the save made while mapping
  // hold exactly the cells of the submaps themselves in the final save.
  ASSERT_GE(mid.submaps.size(), saved.details["submaps"].get<std::size_t>() + 1) << saved.details.dump();
  ASSERT_EQ(mid.submaps.size(), last.submaps.size());
  EXPECT_EQ(mid.nodes.size(), last.nodes.size());
  const auto submap_bytes = [&last](const SlamStateSubmap& submap) {
    SlamState one;
    one.front_end = last.front_end;
    one.submaps.push_back({submap.submap, Pose2D(), {}});
    return EncodeSlamState(one);
  };
  for (std::size_t i = 0; i < last.submaps.size(); ++i) {
    EXPECT_GT(mid.submaps[i].submap->num_scans(), 0u) << "submap " << i;
    EXPECT_EQ(mid.submaps[i].submap->num_scans(), last.submaps[i].submap->num_scans()) << "submap " << i;
    EXPECT_TRUE(submap_bytes(mid.submaps[i]) == submap_bytes(last.submaps[i]))
        << "submap " << i << ": cells differ";
  }
}

std::string FileBytes(const std::filesystem::path& path) {
  std::string bytes(static_cast<std::size_t>(std::filesystem::file_size(path)), '\0');
  std::ifstream in(path, std::ios::binary);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return in ? bytes : std::string();
}

TEST_F(PipelineTest, SavedStateIsLoadedForLocalisationAndNeverWritten) {
  {
    Pipeline mapping(Config(true), Logger());
    ASSERT_EQ(mapping.Start(), "");
    SendRecording(mapping, true);
    ASSERT_TRUE(mapping.Stop());
  }
  const std::filesystem::path file = dir_ / "state" / "last.wsdfstate";
  const std::string bytes = FileBytes(file);
  ASSERT_FALSE(bytes.empty());
  const auto written = std::filesystem::last_write_time(file);
  Pipeline pipeline(Config(true, false, "last"), Logger());
  ASSERT_EQ(pipeline.Start(), "");
  SendRecording(pipeline, true);
  const nlohmann::json status = pipeline.Status();
  std::printf("%s\n", status["localisation"].dump().c_str());
  EXPECT_EQ(status["slam_mode"], "localisation") << status.dump(2);
  EXPECT_EQ(status["localisation"]["scans"], status["projection"]["scans"]) << status.dump(2);
  EXPECT_EQ(status["mode"], "lidar_and_can") << status.dump(2);
  // The same recording against its own map: found by the whole-map search (no set_pose), then tracked.
  EXPECT_GE(status["localisation"]["found"].get<int>(), 1) << status.dump(2);
  EXPECT_GE(2 * status["localisation"]["tracked"].get<int>(), status["localisation"]["scans"].get<int>());
  const daemon::ServiceReply save = Call([&](daemon::ReplyCallback done) { pipeline.SaveMap("last", done); });
  EXPECT_FALSE(save.ok);
  EXPECT_TRUE(Call([&](daemon::ReplyCallback done) { pipeline.Relocalise(done); }).ok);
  EXPECT_TRUE(Call([&](daemon::ReplyCallback done) { pipeline.SetPose(0.0, 0.0, 0.0, done); }).ok);
  EXPECT_EQ(pipeline.Status()["localisation"]["relocalise_requests"], 1);
  EXPECT_TRUE(pipeline.Stop());
  EXPECT_EQ(FileBytes(file), bytes);
  EXPECT_EQ(std::filesystem::last_write_time(file), written);
}

TEST_F(PipelineTest, SavedStateCarriesTheSubmapDescriptions) {
  const std::filesystem::path vocabulary =
      std::filesystem::path(WSDF_SOURCE_DIR) / "config/vocabulary/wsdf-orb-k10d3.voc";
  {
    DaemonConfig config = Config(true);
    config.state.relocalisation_vocabulary = vocabulary;
    Pipeline mapping(config, Logger());
    ASSERT_EQ(mapping.Start(), "");
    SendRecording(mapping, true);
    ASSERT_TRUE(mapping.Stop());
  }
  SlamState saved;
  std::string error;
  ASSERT_TRUE(LoadSlamStateFile(dir_ / "state" / "last.wsdfstate", FrontEndOptions{}, &saved, &error))
      << error;
  ASSERT_FALSE(saved.submaps.empty());
  EXPECT_EQ(saved.vocabulary_id.rfind("wsdfvoc-k10-d3-w1000-crc32-", 0), 0u) << saved.vocabulary_id;
  EXPECT_FALSE(saved.features_id.empty());
  for (const SlamStateSubmap& submap : saved.submaps) {
    EXPECT_FALSE(submap.description.descriptors.empty());
    EXPECT_EQ(submap.description.keypoints_m.size(), submap.description.descriptors.size());
  }
  DaemonConfig config = Config(true, false, "last");
  config.state.relocalisation_vocabulary = vocabulary;
  Pipeline localisation(config, Logger());
  ASSERT_EQ(localisation.Start(), "");
  EXPECT_EQ(localisation.Status()["localisation"]["bow_submaps_from_map"], saved.submaps.size());
  EXPECT_TRUE(localisation.Stop());
}

TEST_F(PipelineTest, LoopClosuresAreProposedByAppearanceWithAVocabulary) {
  // Small submaps, so that the short recording (19 nodes) finishes several.
  DaemonConfig config = Config(true, false, "", "slam: {scans_per_submap: 4, min_scans_per_submap: 2}\n");
  config.state.loop_closure_vocabulary =
      std::filesystem::path(WSDF_SOURCE_DIR) / "config/vocabulary/wsdf-orb-k10d3.voc";
  Pipeline mapping(config, Logger());
  ASSERT_EQ(mapping.Start(), "");
  SendRecording(mapping, true);
  const nlohmann::json status = mapping.Status();
  ASSERT_TRUE(mapping.Stop());
  const nlohmann::json& appearance = status["back_end"]["appearance"];
  EXPECT_GE(status["back_end"]["finished_submaps"].get<int>(), 2) << status["back_end"].dump();
  EXPECT_GE(appearance["queries"].get<int>(), 1) << status["back_end"].dump();
  // Without one: off, and a vocabulary that cannot be read is a configuration error before any socket.
  Pipeline plain(Config(true), Logger());
  ASSERT_EQ(plain.Start(), "");
  EXPECT_EQ(plain.Status()["back_end"]["appearance"]["queries"], 0);
  EXPECT_TRUE(plain.Stop());
  config.state.loop_closure_vocabulary = dir_ / "missing.voc";
  Pipeline missing(config, Logger());
  EXPECT_EQ(missing.Start().rfind("state.loop_closure_vocabulary: ", 0), 0u);
  EXPECT_EQ(missing.msop_port(), 0);
}

TEST_F(PipelineTest, ABadStateFileIsRefusedBeforeAnySocketOpens) {
  std::filesystem::create_directories(dir_ / "state");
  std::ofstream(dir_ / "state" / "cut.wsdfstate", std::ios::binary) << "WSDFSTAT\x01";
  Pipeline cut(Config(true, false, "cut"), Logger());
  const std::string error = cut.LoadState();
  EXPECT_NE(error.find("state.load_state:"), std::string::npos) << error;
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;
  EXPECT_EQ(cut.Start(), error);
  EXPECT_EQ(cut.msop_port(), 0);  // no socket was opened
  Pipeline absent(Config(true, false, "absent"), Logger());
  EXPECT_NE(absent.LoadState().find("absent.wsdfstate: cannot open"), std::string::npos);
}

TEST_F(PipelineTest, ABadRelocalisationVocabularyIsRefusedBeforeAnySocketOpens) {
  std::filesystem::create_directories(dir_ / "state");
  std::ofstream(dir_ / "garbage.voc", std::ios::binary) << "not a vocabulary\n";
  DaemonConfig garbage_config = Config(true, false, "any");
  garbage_config.state.relocalisation_vocabulary = dir_ / "garbage.voc";
  Pipeline garbage(garbage_config, Logger());
  const std::string error = garbage.LoadState();
  EXPECT_NE(error.find("state.load_state:"), std::string::npos) << error;
  EXPECT_NE(error.find("garbage.voc"), std::string::npos) << error;
  EXPECT_EQ(garbage.Start(), error);
  EXPECT_EQ(garbage.msop_port(), 0);  // no socket was opened
  DaemonConfig absent_config = Config(true, false, "any");
  absent_config.state.relocalisation_vocabulary = dir_ / "absent.voc";
  Pipeline absent(absent_config, Logger());
  EXPECT_NE(absent.LoadState().find("absent.voc"), std::string::npos);
  // Mapping mode reads the vocabulary too (its saved states describe their submaps with it).
  DaemonConfig mapping_config = Config(true);
  mapping_config.state.relocalisation_vocabulary = dir_ / "garbage.voc";
  Pipeline mapping(mapping_config, Logger());
  const std::string mapping_error = mapping.Start();
  EXPECT_EQ(mapping_error.rfind("state.relocalisation_vocabulary:", 0), 0u) << mapping_error;
  EXPECT_EQ(mapping.msop_port(), 0);
}

TEST_F(PipelineTest, CanFramesAreMappedIntoTheLidarClockOfAFastReplay) {
  Pipeline pipeline(Config(true, true), Logger());
  ASSERT_EQ(pipeline.Start(), "");
  SendRecording(pipeline, true);  // at 2x: two seconds of the log in one of the host's
  pipeline.UpdateRates();
  const nlohmann::json status = pipeline.Status();
  EXPECT_EQ(status["can"]["stamp_clock"], "lidar") << status.dump(2);
  const nlohmann::json& clock = status["can"]["clock"];
  ASSERT_TRUE(clock.contains("rate")) << status.dump(2);
  EXPECT_NEAR(clock["rate"].get<double>(), 2.0, 0.2) << status.dump(2);
  // The synthesised packets carry the log's time, so the offset is that of the log's clock to the host's.
  EXPECT_LT(clock["offset_s"].get<double>(), -1.0e8) << status.dump(2);
  EXPECT_GT(clock["mapped_frames"].get<int>(), 100) << status.dump(2);
  // Frames before the fit holds cannot be placed in time; the rest reach the odometry.
  EXPECT_GT(clock["unmapped_no_fit"].get<int>(), 0) << status.dump(2);
  EXPECT_GT(status["can"]["wheel_samples"].get<int>(), 50) << status.dump(2);
  EXPECT_EQ(status["can"]["out_of_order_frames"].get<int>(), 0) << status.dump(2);
  const std::optional<daemon::PoseMessage> pose = pipeline.LatestPose();
  ASSERT_TRUE(pose);
  // Poses are stamped in the LiDAR's clock: the CSAIL log of December 2005.
  EXPECT_NEAR(static_cast<double>(pose->sensor_stamp_ns) * 1e-9, 1.1348e9, 1.0e6);
  EXPECT_TRUE(pipeline.Stop());
}

TEST_F(PipelineTest, GarbageDatagramsAreCountedAndTheLidarStillWorks) {
  Pipeline pipeline(Config(false), Logger());
  ASSERT_EQ(pipeline.Start(), "");
  test::LoopbackSender::SendGarbage(test::TestPort(0), 200);
  test::LoopbackSender::SendGarbage(test::TestPort(1), 50);
  SendRecording(pipeline, false, 250);
  const nlohmann::json status = pipeline.Status();
  EXPECT_GE(status["lidar"]["rejected_datagrams"].get<int>(), 250) << status.dump(2);
  EXPECT_GE(status["front_end"]["scans"].get<int>(), 30) << status.dump(2);
  EXPECT_EQ(status["mode"], "lidar_only");
  EXPECT_GT(status["log_messages_suppressed"].get<int>(), 0);
  EXPECT_TRUE(pipeline.Stop());
}

TEST_F(PipelineTest, SilentCanBusDegradesToLidarOnly) {
  Pipeline pipeline(Config(true), Logger());
  ASSERT_EQ(pipeline.Start(), "");
  SendRecording(pipeline, false);  // CAN input open, nothing sent on it.
  const nlohmann::json status = pipeline.Status();
  EXPECT_EQ(status["mode"], "lidar_only_can_silent") << status.dump(2);
  EXPECT_GE(status["front_end"]["scans"].get<int>(), 30);
  EXPECT_EQ(status["can"]["lidar_only_scans"], status["front_end"]["scans"]);
  EXPECT_EQ(status["state"], "tracking");
  EXPECT_TRUE(pipeline.Stop());
}

TEST_F(PipelineTest, GarbageOnTheCanInputIsCountedAndTheCanStillWorks) {
  Pipeline pipeline(Config(true), Logger());
  ASSERT_EQ(pipeline.Start(), "");
  const int fd = socket(AF_UNIX, SOCK_DGRAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  const std::string path = (dir_ / "can.sock").string();
  std::strncpy(address.sun_path, path.c_str(), sizeof(address.sun_path) - 1);
  const std::uint8_t junk[5] = {1, 2, 3, 4, 5};
  for (int i = 0; i < 20; ++i)
    sendto(fd, junk, sizeof(junk), 0, reinterpret_cast<const sockaddr*>(&address), sizeof(address));
  close(fd);
  SendRecording(pipeline, true, 0, 20);
  const nlohmann::json status = pipeline.Status();
  EXPECT_EQ(status["can"]["rejected_datagrams"].get<int>(), 20) << status.dump(2);
  EXPECT_EQ(status["mode"], "lidar_and_can");
  EXPECT_GT(status["can"]["wheel_samples"].get<int>(), 100);
  EXPECT_EQ(status["can"]["lidar_only_scans"].get<int>(), 0);
  EXPECT_TRUE(pipeline.Stop());
}

TEST_F(PipelineTest, SilentLidarIsReportedAndStopIsClean) {
  Pipeline pipeline(Config(true), Logger());
  ASSERT_EQ(pipeline.Start(), "");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(pipeline.Status()["mode"], "waiting_for_lidar");
  EXPECT_TRUE(pipeline.Health().front_end_alive);
  EXPECT_FALSE(pipeline.Health().any_scan);
  EXPECT_TRUE(pipeline.Stop());  // Saves an empty map: still a valid map.
  EXPECT_TRUE(std::filesystem::exists(dir_ / "state" / "last.yaml"));
}

}  // namespace
}  // namespace wsdf::runtime
