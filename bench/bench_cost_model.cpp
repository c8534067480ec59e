// bench_cost_model [--latency S] [--bandwidth B/s] [--merge S] [--active A] [--triangles T]
//                  [--transparent | --fragments F]:
// parallel/cost_model's predicted compositing time per 1280x1024 frame for each strategy
// and sort-middle, at 2 to 4096 ranks; one JSON line per rank count. The defaults are the
// model's own constants (measured here by bench/composite); pass a cluster's alpha and beta
// to see where its crossovers fall.
#include <cstdlib>
#include <cstring>
#include <string>

#include <nlohmann/json.hpp>

#include "parallel/cost_model.hpp"

int main(int argc, char** argv) {
  using namespace strata::parallel;
  NetworkModel model;
  FrameLoad load;
  load.pixels = 1280 * 1024;
  load.active = 0.4;
  load.triangles = 1'000'000;
  bool transparent = false;
  double fragments = -1;  // --fragments F: the count itself, instead of one layer over the drawn pixels
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&] {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_cost_model: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return std::atof(argv[++i]);
    };
    if (a == "--latency")
      model.latency_s = next();
    else if (a == "--bandwidth")
      model.bytes_per_s = next();
    else if (a == "--merge")
      model.merge_pixel_s = next();
    else if (a == "--active")
      load.active = next();
    else if (a == "--triangles")
      load.triangles = static_cast<std::int64_t>(next());
    else if (a == "--transparent")
      transparent = true;
    else if (a == "--fragments")
      fragments = next(), transparent = true;
    else {
      std::printf(
          "usage: bench_cost_model [--latency S] [--bandwidth B/s] [--merge S] [--active A] "
          "[--triangles T] [--transparent | --fragments F]\n");
      return a == "--help" ? 0 : 2;
    }
  }
  for (int p = 2; p <= 4096; p *= 2) {
    for (int q : {p, p + p / 2}) {
      if (q > 4096) continue;
      load.ranks = q;
      load.fragments = !transparent     ? 0
                       : fragments >= 0 ? static_cast<std::int64_t>(fragments)
                                        : static_cast<std::int64_t>(load.active * load.pixels);
      const Prediction t = predict(load, model, 4);
      const FrameChoice c = choose_frame(load, FrameMode::Auto, model, 4);
      nlohmann::json j = {
          {"bench", "cost_model"},
          {"ranks", q},
          {"triangles", load.triangles},
          {"active", load.active},
          {"direct_send_ms", t.direct_send * 1e3},
          {"binary_swap_ms", t.binary_swap * 1e3},
          {"radix_k4_ms", t.radix_k * 1e3},
          {"sort_middle_ms", t.sort_middle * 1e3},
          {"choice", std::string(mode_name(c.mode)) +
                         (c.mode == FrameMode::SortLast ? "/" + std::string(to_string(c.strategy)) : "")}};
      std::printf("%s\n", j.dump().c_str());
    }
  }
  return 0;
}
