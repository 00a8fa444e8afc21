#pragma once

// ThreadSanitizer sees no synchronisation inside Debian's TBB (its library is built without
// ThreadSanitizer, and the `tsan` preset leaves TBB's headers uninstrumented): a parallel loop's
// tasks would look unordered with the code around the loop and every result would be reported as
// a race. TsanRegion tells it what TBB guarantees instead: everything before the loop (fork(),
// called with the body already built) happens before every task, every task before everything
// after the join. Tasks stay unordered among
// themselves (they acquire only the start and release only the end), so a race between two tasks
// is still reported. Outside a ThreadSanitizer build it is empty and compiles away.

#if defined(__SANITIZE_THREAD__)
#define FRENETIX_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define FRENETIX_TSAN 1
#endif
#endif

#ifdef FRENETIX_TSAN
extern "C" void __tsan_acquire(void* addr);
extern "C" void __tsan_release(void* addr);
#endif

namespace frenetix {

class TsanRegion {
  public:
    TsanRegion() = default;
    TsanRegion(const TsanRegion&) = delete;
    TsanRegion& operator=(const TsanRegion&) = delete;

    /// Right before the loop starts, on its thread, given the loop bodies: what the tasks read of
    /// them (their captures) must be written before the release. The compiler may otherwise
    /// sink a body's construction past it (its address has not escaped yet): it is made to.
    template <class... Bodies>
    void fork([[maybe_unused]] const Bodies&... bodies) {
#ifdef FRENETIX_TSAN
        (escape(&bodies), ...);
        __tsan_release(&start_);
#endif
    }
    /// At the start and the end of every task body.
    void task_begins() {
#ifdef FRENETIX_TSAN
        __tsan_acquire(&start_);
#endif
    }
    void task_ends() {
#ifdef FRENETIX_TSAN
        __tsan_release(&end_);
#endif
    }
    /// task_begins() now, task_ends() when it goes out of scope (a body that returns early).
    class Task {
      public:
        explicit Task(TsanRegion& r) : region_(r) { region_.task_begins(); }
        ~Task() { region_.task_ends(); }
        Task(const Task&) = delete;
        Task& operator=(const Task&) = delete;

      private:
        TsanRegion& region_;
    };
    [[nodiscard]] Task task() {
        return Task(*this);
    }
    /// After the loop has joined, on the thread that started it.
    void joined() {
#ifdef FRENETIX_TSAN
        __tsan_acquire(&end_);
#endif
    }

  private:
#ifdef FRENETIX_TSAN
    static void escape(const void* p) { asm volatile("" : : "g"(p) : "memory"); }
#endif
    [[maybe_unused]] char start_ = 0, end_ = 0;
};

}  // namespace frenetix
