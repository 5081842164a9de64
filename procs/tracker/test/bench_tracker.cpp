/* bench_tracker: tracker time per frame for 32 robots + ball (target
 * < 0.2 ms), against the time to decode the same DETECTIONS message and to
 * encode the OBJECTS, measured in the same run. */
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "../tracker_core.h"
#include "scene.h"

namespace {

using Clock = std::chrono::steady_clock;

double us_since(Clock::time_point t0) { return std::chrono::duration<double, std::micro>(Clock::now() - t0).count(); }

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

int main()
{
    const int frames = 500, passes = 5;
    scene::Scene s = scene::crowd(32);
    std::mt19937_64 rng(1);
    std::vector<std::vector<uint8_t>> encoded;
    for (int f = 0; f < frames; f++) {
        xb::detections_t d = scene::detections(s, f, rng);
        encoded.emplace_back(d.getEncodedSize());
        d.encode(encoded.back().data(), 0, (int)encoded.back().size());
    }
    std::vector<double> t_decode, t_track, t_encode;
    size_t checksum = 0;
    for (int p = 0; p < passes; p++) {
        xbt::Tracker tr(xbt::tracker_config_defaults());
        std::vector<std::string> problems;
        for (int f = 0; f < frames; f++) {
            xb::detections_t d;
            auto t0 = Clock::now();
            d.decode(encoded[f].data(), 0, (int)encoded[f].size());
            t_decode.push_back(us_since(t0));
            xb::objects_t o;
            t0 = Clock::now();
            tr.add_detections(d, &problems);
            tr.objects(d.utime, &o);
            t_track.push_back(us_since(t0));
            std::vector<uint8_t> buf(o.getEncodedSize());
            t0 = Clock::now();
            o.encode(buf.data(), 0, (int)buf.size());
            t_encode.push_back(us_since(t0));
            checksum += o.robots.size();
        }
    }
    printf("tracker, 32 robots + ball, %d frames x %d passes (%zu robot states out)\n", frames, passes, checksum);
    printf("  decode DETECTIONS (baseline)  median %7.2f us\n", median(t_decode));
    printf("  tracker update + OBJECTS      median %7.2f us   (target < 200 us)\n", median(t_track));
    printf("  encode OBJECTS                median %7.2f us\n", median(t_encode));
    printf("  tracker / decode              %7.1f x\n", median(t_track) / median(t_decode));
    return 0;
}
