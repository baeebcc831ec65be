// Sanitizer canaries: each mode commits one bug that the sanitizer build must report, so a
// setting that silences a sanitizer (a suppression too broad, OpenMP support lost) fails CI.
//   canary heap | leak | ubsan | race | clean-omp
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

int heap_overflow() {
    std::vector<int> v(8, 1);
    volatile int i = 8;
    return v.data()[i];  // one past the end
}

int leak() {
    // Many blocks, each pointer dropped at once: LeakSanitizer scans stacks and registers
    // conservatively, and one block's stale pointer left there hid the leak now and then.
    int r = 0;
    for (int k = 0; k < 256; ++k) {
        int* p = new int[64];
        std::memset(p, 1, 64 * sizeof(int));
        volatile int* keep = p;
        r |= keep[3] & 1;
    }
    return r;
}

int signed_overflow() {
    volatile int big = 2147483647;
    return big + 1;
}

int omp_race() {
    float sum = 0.0f;  // shared, no reduction: a race between the threads
#pragma omp parallel for num_threads(2)
    for (int i = 0; i < 4096; ++i) sum += static_cast<float>(i);
    return sum > 0.0f;
}

int omp_clean() {
    // The pattern the solver uses: passes separated by the implicit barrier of `omp for`.
    std::vector<float> a(4096, 1.0f), b(4096);
#pragma omp parallel num_threads(2)
    for (int round = 0; round < 50; ++round) {
#pragma omp for
        for (int i = 0; i < 4096; ++i) b[i] = a[4095 - i] * 0.5f;
#pragma omp for
        for (int i = 0; i < 4096; ++i) a[i] = b[(i + 7) % 4096] + 1.0f;
    }
    return a[0] > 0.0f;
}

}  // namespace

int main(int argc, char** argv) {
    const char* mode = argc > 1 ? argv[1] : "";
    int r = 0;
    if (!std::strcmp(mode, "heap")) r = heap_overflow();
    else if (!std::strcmp(mode, "leak")) r = leak();
    else if (!std::strcmp(mode, "ubsan")) r = signed_overflow();
    else if (!std::strcmp(mode, "race")) r = omp_race();
    else if (!std::strcmp(mode, "clean-omp")) r = omp_clean();
    else return 2;
    std::printf("canary %s: %d\n", mode, r);
    return 0;
}
