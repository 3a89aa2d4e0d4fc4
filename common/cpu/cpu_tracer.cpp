#include "common/cpu/cpu_tracer.h"

#include "common/march/method_dispatch.h"

namespace isotrace {

template <class R>
CpuTracer<R>::CpuTracer(const Plan& plan, const SceneDataOptions& options)
    : plan_(plan), scene_(make_scene_data<R>(plan, options)), surfaces_(plan) {}

template <class R>
core::Ray<R> CpuTracer<R>::primary_ray(int i, int j) const {
  return core::primary_ray(scene_.camera, scene_.width, scene_.height, i, j);
}

template <class R>
core::PixelResult<R> CpuTracer<R>::render_pixel(int i, int j) const {
  return render_ray(primary_ray(i, j));
}

template <class R>
core::PixelResult<R> CpuTracer<R>::render_ray(const core::Ray<R>& ray) const {
  return with_methods(plan_.march.test, plan_.march.refine, [&]<IntervalTest T, Refiner F>() {
    return core::render_ray<T, F>(scene_, surfaces_, ray);
  });
}

template <class R>
core::Hit<R> CpuTracer<R>::trace_ray(const core::Ray<R>& ray, R t_max, unsigned& evals) const {
  return with_methods(plan_.march.test, plan_.march.refine, [&]<IntervalTest T, Refiner F>() {
    core::Tally tally{};
    tally.evals = evals;
    const core::Hit<R> hit = core::trace_ray<T, F>(scene_, surfaces_, ray, t_max, tally);
    evals = tally.evals;
    return hit;
  });
}

template class CpuTracer<float>;
template class CpuTracer<double>;

}  // namespace isotrace
