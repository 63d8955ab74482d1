// Encoding time: lowering a domain on an instance and writing its clauses at
// the instance's horizon (into a clause buffer, no solver). One Markdown row
// per instance: atoms, actions, variables, clauses, best of R runs in ms of
// process CPU time (robust when other jobs share the machine).
#include <algorithm>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <string>

#include <hybrid/encode/encoder.hpp>
#include <hybrid/model/lower.hpp>

#include "legged/domain.hpp"
#include "legged/load.hpp"
#include "manipulation/domain.hpp"
#include "manipulation/load.hpp"

namespace {

double cpu_ms() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

template <class D> void measure(const typename D::instance& in, const std::string& name, int reps) {
    double best_lower = 1e9, best_encode = 1e9;
    hybrid::encode::clause_buffer buf;
    hybrid::model::ground_problem g;
    for (int r = 0; r < reps; ++r) {
        double t0 = cpu_ms();
        g = hybrid::model::lower<D>(in);
        double t1 = cpu_ms();
        buf.num_vars = 0; // keep the capacity: measure the encoding, not page faults
        buf.literals.clear();
        buf.ends.clear();
        hybrid::encode::encoder enc(g);
        enc.add_goal(buf, in.horizon);
        double t2 = cpu_ms();
        best_lower = std::min(best_lower, t1 - t0);
        best_encode = std::min(best_encode, t2 - t1);
    }
    std::cout << "| " << name << " | " << in.horizon << " | " << g.num_atoms << " | " << g.num_actions << " | "
              << buf.num_vars << " | " << buf.size() << " | " << best_lower << " | " << best_encode << " | "
              << best_lower + best_encode << " |\n";
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: encode_bench EXAMPLES_DIR [REPS]\n";
        return 1;
    }
    const std::filesystem::path examples = argv[1];
    const int reps = argc > 2 ? std::stoi(argv[2]) : 5;
    std::cout << "| instance | horizon | atoms | actions | variables | clauses | lower ms | encode ms | total ms |\n"
              << "|---|---|---|---|---|---|---|---|---|\n";
    for (const char* dir : {"legged", "manipulation"}) {
        std::vector<std::filesystem::path> files;
        for (const auto& e : std::filesystem::directory_iterator(examples / dir / "instances"))
            if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const auto& f : files) {
            if (std::string(dir) == "legged")
                measure<legged::domain>(legged::load_instance(f), f.stem(), reps);
            else
                measure<manipulation::domain>(manipulation::load_instance(f), f.stem(), reps);
        }
    }
}
