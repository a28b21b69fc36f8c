// Timed lighting: step, ramp and sine events on a named light, "all" (every light and the
// headlight), "headlight" or "ambient" (the ambient colour of every light and the headlight).
// Gains multiply the model's colours as loaded; overlapping events multiply. The scenario keys
// (lighting_schedule.h) are described here too.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "perturb/perturbation.h"
#include "perturb/perturbed_world.h"
#include "perturb/perturbations.h"
#include "schema/fields.h"

namespace pmvs {

const std::vector<std::pair<std::string, LightingKind>>& LightingKindNames() {
  static const std::vector<std::pair<std::string, LightingKind>> names = {
      {"step", LightingKind::kStep}, {"ramp", LightingKind::kRamp}, {"sine", LightingKind::kSine}};
  return names;
}
namespace {

// Gains multiply the model's original colours (kept at construction), so teach and run lighting
// never compound.
class LightingSchedule : public Perturbation {
 public:
  LightingSchedule(const Perturbations& p, const mjModel* m);
  void ApplyTeach(PerturbedWorld* w) override;
  void ApplyWorld(PerturbedWorld* w, double t) override;

 private:
  struct State;  // per-light gains and poses
  void Write(mjModel* m, mjData* d, const State& s) const;
  void Accumulate(const LightingEvent& e, int index, double weight, bool sine_phase, double t,
                  State* s) const;
  std::vector<int> Targets(const LightingEvent& e) const;  // light ids; -1 = headlight

  std::vector<LightingEvent> run_, teach_;
  int nlight_ = 0;
  std::vector<float> diffuse0_, ambient0_, specular0_;  // nlight x 3
  std::vector<double> pos0_, dir0_;                     // nlight x 3
  float head_diffuse0_[3], head_ambient0_[3], head_specular0_[3];
};

struct LightingSchedule::State {
  // Index nlight is the headlight.
  std::vector<Eigen::Vector3d> diffuse, ambient, specular;
  std::vector<Eigen::Vector3d> pos, dir;
};

std::string Key(bool teach, int i, const char* field) {
  return std::string("perturbations.") + (teach ? "teach_lighting." : "lighting.") +
         std::to_string(i) + "." + field;
}

LightingSchedule::LightingSchedule(const Perturbations& p, const mjModel* m)
    : run_(p.lighting), teach_(p.teach_lighting), nlight_(m->nlight) {
  // Directions are kept as written in the scenario (so its dump reruns identically) and
  // normalised here, once.
  for (std::vector<LightingEvent>* events : {&run_, &teach_}) {
    for (LightingEvent& e : *events) {
      if (e.direction) e.direction->normalize();
    }
  }
  diffuse0_.assign(m->light_diffuse, m->light_diffuse + 3 * m->nlight);
  ambient0_.assign(m->light_ambient, m->light_ambient + 3 * m->nlight);
  specular0_.assign(m->light_specular, m->light_specular + 3 * m->nlight);
  pos0_.assign(m->light_pos, m->light_pos + 3 * m->nlight);
  dir0_.assign(m->light_dir, m->light_dir + 3 * m->nlight);
  for (int c = 0; c < 3; ++c) {
    head_diffuse0_[c] = m->vis.headlight.diffuse[c];
    head_ambient0_[c] = m->vis.headlight.ambient[c];
    head_specular0_[c] = m->vis.headlight.specular[c];
  }
  for (int pass = 0; pass < 2; ++pass) {
    const bool teach = pass == 1;
    const std::vector<LightingEvent>& events = teach ? teach_ : run_;
    for (size_t i = 0; i < events.size(); ++i) {
      const LightingEvent& e = events[i];
      const bool group = e.light == "all" || e.light == "headlight" || e.light == "ambient";
      if (!group) {
        const int id = mj_name2id(m, mjOBJ_LIGHT, e.light.c_str());
        if (id < 0) {
          std::string known;
          for (int l = 0; l < m->nlight; ++l) {
            const char* n = mj_id2name(m, mjOBJ_LIGHT, l);
            known += std::string(" ") + (n ? n : "?");
          }
          throw InputError(Key(teach, i, "light") + ": no light '" + e.light +
                           "' in the model; known: all headlight ambient" + known);
        }
        if ((e.position || e.direction) && m->light_bodyid[id] != 0) {
          throw InputError(Key(teach, i, "light") + ": light '" + e.light +
                           "' is not fixed in the world and cannot be moved");
        }
      } else if (e.position || e.direction) {
        throw InputError(Key(teach, i, e.position ? "position" : "direction") +
                         ": only a named light can be moved, not '" + e.light + "'");
      }
      if (e.light == "ambient" && (e.diffuse || e.specular)) {
        throw InputError(Key(teach, i, e.diffuse ? "diffuse" : "specular") +
                         ": light 'ambient' takes only an ambient gain");
      }
    }
  }
}

std::vector<int> LightingSchedule::Targets(const LightingEvent& e) const {
  std::vector<int> ids;
  if (e.light == "all" || e.light == "ambient") {
    for (int l = 0; l <= nlight_; ++l) ids.push_back(l);
  } else if (e.light == "headlight") {
    ids.push_back(nlight_);
  }
  return ids;  // a named light is resolved by the caller (needs the model)
}

void LightingSchedule::Accumulate(const LightingEvent& e, int light, double w, bool sine, double t,
                                  State* s) const {
  auto gain = [&](const std::optional<Eigen::Vector3d>& g, Eigen::Vector3d* acc) {
    if (!g) return;
    Eigen::Vector3d f;
    if (sine) {
      f = *g * (1.0 + e.amplitude * std::sin(2 * M_PI * e.frequency_hz * (t - e.start_s)));
    } else {
      f = Eigen::Vector3d::Ones() + w * (*g - Eigen::Vector3d::Ones());
    }
    *acc = acc->cwiseProduct(f.cwiseMax(0.0));
  };
  gain(e.diffuse, &s->diffuse[light]);
  gain(e.ambient, &s->ambient[light]);
  gain(e.specular, &s->specular[light]);
  if (light < nlight_) {
    const double ww = sine ? 1.0 : w;
    if (e.position) s->pos[light] += ww * (*e.position - s->pos[light]);
    if (e.direction) {
      const Eigen::Vector3d dd = s->dir[light] + ww * (*e.direction - s->dir[light]);
      if (dd.norm() > 1e-12) s->dir[light] = dd.normalized();
    }
  }
}

void LightingSchedule::Write(mjModel* m, mjData* d, const State& s) const {
  for (int l = 0; l < nlight_; ++l) {
    for (int c = 0; c < 3; ++c) {
      m->light_diffuse[3 * l + c] = static_cast<float>(diffuse0_[3 * l + c] * s.diffuse[l](c));
      m->light_ambient[3 * l + c] = static_cast<float>(ambient0_[3 * l + c] * s.ambient[l](c));
      m->light_specular[3 * l + c] = static_cast<float>(specular0_[3 * l + c] * s.specular[l](c));
    }
    if (m->light_bodyid[l] == 0) {  // fixed in the world: body frame = world frame
      for (int c = 0; c < 3; ++c) {
        m->light_pos[3 * l + c] = d->light_xpos[3 * l + c] = s.pos[l](c);
        m->light_dir[3 * l + c] = d->light_xdir[3 * l + c] = s.dir[l](c);
      }
    }
  }
  for (int c = 0; c < 3; ++c) {
    m->vis.headlight.diffuse[c] = static_cast<float>(head_diffuse0_[c] * s.diffuse[nlight_](c));
    m->vis.headlight.ambient[c] = static_cast<float>(head_ambient0_[c] * s.ambient[nlight_](c));
    m->vis.headlight.specular[c] = static_cast<float>(head_specular0_[c] * s.specular[nlight_](c));
  }
}

void LightingSchedule::ApplyTeach(PerturbedWorld* w) {
  mjModel* m = w->m;
  mjData* d = w->d;
  State s;
  s.diffuse.assign(nlight_ + 1, Eigen::Vector3d::Ones());
  s.ambient = s.specular = s.diffuse;
  for (int l = 0; l < nlight_; ++l) {
    s.pos.emplace_back(pos0_[3 * l], pos0_[3 * l + 1], pos0_[3 * l + 2]);
    s.dir.emplace_back(dir0_[3 * l], dir0_[3 * l + 1], dir0_[3 * l + 2]);
  }
  for (size_t i = 0; i < teach_.size(); ++i) {
    const LightingEvent& e = teach_[i];
    std::vector<int> ids = Targets(e);
    if (ids.empty()) ids.push_back(mj_name2id(m, mjOBJ_LIGHT, e.light.c_str()));
    for (int l : ids) Accumulate(e, l, 1.0, false, 0.0, &s);
  }
  Write(m, d, s);
}

void LightingSchedule::ApplyWorld(PerturbedWorld* world, double t) {
  mjModel* m = world->m;
  mjData* d = world->d;
  State s;
  s.diffuse.assign(nlight_ + 1, Eigen::Vector3d::Ones());
  s.ambient = s.specular = s.diffuse;
  for (int l = 0; l < nlight_; ++l) {
    s.pos.emplace_back(pos0_[3 * l], pos0_[3 * l + 1], pos0_[3 * l + 2]);
    s.dir.emplace_back(dir0_[3 * l], dir0_[3 * l + 1], dir0_[3 * l + 2]);
  }
  for (const LightingEvent& e : run_) {
    if (t < e.start_s) continue;
    const bool ended = e.end_s && t >= *e.end_s;
    double w = 1.0;
    if (e.kind == LightingKind::kRamp) {
      const double len = e.end_s ? *e.end_s - e.start_s : 0.0;
      w = len > 0 ? std::clamp((t - e.start_s) / len, 0.0, 1.0) : 1.0;  // held after end_s
    } else if (ended) {
      continue;  // step and sine last from start_s to end_s
    }
    std::vector<int> ids = Targets(e);
    if (ids.empty()) ids.push_back(mj_name2id(m, mjOBJ_LIGHT, e.light.c_str()));
    for (int l : ids) Accumulate(e, l, w, e.kind == LightingKind::kSine, t, &s);
  }
  Write(m, d, s);
}

// A light event; `timed` = false for teach_lighting, whose events have no times.
void LightFields(FieldVisitor& v, LightingEvent& e, bool timed) {
  v.String("light", e.light,
           [](const std::string& light) { return light.empty() ? "must name a light" : ""; });
  v.Vector("diffuse", e.diffuse, NonNegative(), /*scalar_ok=*/true);
  v.Vector("ambient", e.ambient, NonNegative(), /*scalar_ok=*/true);
  v.Vector("specular", e.specular, NonNegative(), /*scalar_ok=*/true);
  v.Vector("position", e.position, AnyFinite());
  v.Vector("direction", e.direction, AnyFinite());
  v.Check(!e.direction || e.direction->norm() >= 1e-9, "direction", "must not be the zero vector");
  if (timed) {
    v.Double("start_s", e.start_s, NonNegative());
    v.Double("end_s", e.end_s, NonNegative());
    v.Enum("kind", e.kind, LightingKindNames());
    v.Double("frequency_hz", e.frequency_hz, NonNegative());
    v.Double("amplitude", e.amplitude, NonNegative());
    v.Check(!e.end_s || *e.end_s > e.start_s, "end_s", "must be later than start_s");
    v.Check(e.kind != LightingKind::kRamp || e.end_s, "end_s", "a ramp needs end_s");
    v.Check(e.kind != LightingKind::kSine || e.frequency_hz > 0, "frequency_hz",
            "a sine needs frequency_hz > 0");
  }
  v.Check(e.diffuse || e.ambient || e.specular || e.position || e.direction, "",
          "changes nothing: give diffuse, ambient, specular, position or direction");
}

}  // namespace

void LightingFields(FieldVisitor& v, const std::string& name, std::vector<LightingEvent>& events) {
  v.ListOf(name, events, {}, [](FieldVisitor& e, LightingEvent& event, std::size_t) {
    LightFields(e, event, /*timed=*/true);
  });
}

void TeachLightingFields(FieldVisitor& v, const std::string& name,
                         std::vector<LightingEvent>& events) {
  v.ListOf(name, events, {}, [](FieldVisitor& e, LightingEvent& event, std::size_t) {
    LightFields(e, event, /*timed=*/false);
  });
}

// Both lists: teach_lighting's line has no mechanism of its own.
std::unique_ptr<Perturbation> MakeLighting(const Perturbations& p, const PerturbationContext&,
                                           PerturbedWorld* w) {
  const bool none = p.lighting.empty() && p.teach_lighting.empty();
  if (none && w == nullptr) return nullptr;  // nothing to light, and no world to light it in
  RequireWorld(w, p.lighting.empty() ? "teach_lighting" : "lighting");
  return std::make_unique<LightingSchedule>(p, w->m);
}

}  // namespace pmvs
