#include "scenario.h"

#include <libconfig.h>
#include <unistd.h>

#include <cmath>
#include <cstring>

#include "xb_cfg.h"

namespace sim {

namespace {

struct Reader {
    const std::string &path;
    std::string *err;
    bool failed = false;

    void fail(const std::string &what)
    {
        if (!failed)
            *err = path + ": " + what;
        failed = true;
    }
};

bool number(const config_setting_t *g, const char *key, double *out)
{
    const config_setting_t *s = config_setting_get_member(g, key);
    if (!s)
        return false;
    const int t = config_setting_type(s);
    if (t == CONFIG_TYPE_FLOAT)
        *out = config_setting_get_float(s);
    else if (t == CONFIG_TYPE_INT || t == CONFIG_TYPE_INT64)
        *out = (double)config_setting_get_int64(s);
    else
        return false;
    return true;
}

// Optional number: keeps *out when the key is absent, fails on a wrong type.
void optional(Reader &r, const config_setting_t *g, const char *key, double *out)
{
    if (g && config_setting_get_member(g, key) && !number(g, key, out))
        r.fail(std::string("setting '") + key + "' is not a number");
}

double required(Reader &r, const config_setting_t *g, const char *key, const std::string &where)
{
    double v = 0;
    if (!number(g, key, &v))
        r.fail(where + ": missing or non-numeric '" + key + "'");
    return v;
}

std::string resolve(const std::string &scenario, const std::string &name)
{
    if (!name.empty() && name[0] == '/')
        return name;
    const size_t slash = scenario.rfind('/');
    const std::string beside = (slash == std::string::npos ? std::string(".") : scenario.substr(0, slash)) + "/" + name;
    if (access(beside.c_str(), R_OK) == 0)
        return beside;
    return std::string(xb_config_dir()) + "/" + name;
}

void read_robots(Reader &r, const config_setting_t *list, Scenario *out)
{
    if (!list || !config_setting_is_list(list)) {
        r.fail("'scenario.robots' must be a list ( {...}, ... )");
        return;
    }
    for (int i = 0; i < config_setting_length(list); i++) {
        const config_setting_t *e = config_setting_get_elem(list, i);
        const std::string where = "robots[" + std::to_string(i) + "]";
        const char *team = nullptr, *drive = nullptr;
        ScenarioRobot sr;
        config_setting_lookup_string(e, "team", &team);
        if (!team || (strcmp(team, "YELLOW") && strcmp(team, "BLUE"))) {
            r.fail(where + ": team must be \"YELLOW\" or \"BLUE\"");
            return;
        }
        sr.team = strcmp(team, "BLUE") == 0;
        sr.id = (int)required(r, e, "id", where);
        sr.x = required(r, e, "x", where);
        sr.y = required(r, e, "y", where);
        sr.phi = required(r, e, "phi", where);
        sr.drive = Drive::FIRMWARE;
        if (config_setting_lookup_string(e, "drive", &drive) == CONFIG_TRUE) {
            if (!strcmp(drive, "voltage"))
                sr.drive = Drive::VOLTAGE;
            else if (strcmp(drive, "firmware"))
                r.fail(where + ": drive must be \"firmware\" or \"voltage\"");
        }
        if (sr.id < 0 || sr.id > 15)
            r.fail(where + ": id must be 0..15");
        const xb_field_params_t &f = out->field;
        if (std::fabs(sr.x) > f.length / 2 + f.boundary || std::fabs(sr.y) > f.width / 2 + f.boundary)
            r.fail(where + ": position outside the walls");
        for (const ScenarioRobot &o : out->robots)
            if (o.team == sr.team && o.id == sr.id)
                r.fail(where + ": duplicate team and id");
        out->robots.push_back(sr);
    }
}

void read_options(Reader &r, const config_setting_t *sc, Scenario *out)
{
    const config_setting_t *ball = config_setting_get_member(sc, "ball");
    optional(r, ball, "x", &out->ball_pos.x());
    optional(r, ball, "y", &out->ball_pos.y());
    optional(r, ball, "vx", &out->ball_vel.x());
    optional(r, ball, "vy", &out->ball_vel.y());
    const config_setting_t *cam = config_setting_get_member(sc, "camera");
    CameraNoise &n = out->noise;
    n.fps = out->camera.fps;
    for (auto [key, v] : {std::pair<const char *, double *>{"fps", &n.fps}, {"latency", &n.latency},
                          {"sigma_xy", &n.sigma_xy}, {"sigma_phi", &n.sigma_phi}, {"dropout", &n.dropout},
                          {"ball_dropout", &n.ball_dropout}, {"misread", &n.misread}})
        optional(r, cam, key, v);
    if (n.fps <= 0 || n.latency < 0)
        r.fail("camera: fps must be > 0 and latency >= 0");
    const config_setting_t *bm = config_setting_get_member(sc, "ball_model");
    BallParams &b = out->world.ball;
    for (auto [key, v] : {std::pair<const char *, double *>{"mu_slide", &b.mu_slide}, {"mu_roll", &b.mu_roll},
                          {"restitution_wall", &b.restitution_wall}, {"restitution_robot", &b.restitution_robot},
                          {"restitution_goal", &b.restitution_goal}})
        optional(r, bm, key, v);
}

// Every setting a scenario may hold: anything else is a typo, not a default.
const char *const kKnown[] = {
    "scenario.robot_config", "scenario.field_config",
    "scenario.robots.[].team", "scenario.robots.[].id", "scenario.robots.[].x", "scenario.robots.[].y",
    "scenario.robots.[].phi", "scenario.robots.[].drive",
    "scenario.ball.x", "scenario.ball.y", "scenario.ball.vx", "scenario.ball.vy",
    "scenario.camera.fps", "scenario.camera.latency", "scenario.camera.sigma_xy", "scenario.camera.sigma_phi",
    "scenario.camera.dropout", "scenario.camera.ball_dropout", "scenario.camera.misread",
    "scenario.ball_model.mu_slide", "scenario.ball_model.mu_roll", "scenario.ball_model.restitution_wall",
    "scenario.ball_model.restitution_robot", "scenario.ball_model.restitution_goal", nullptr};

}  // namespace

int load_scenario(const std::string &path, Scenario *out, std::string *err)
{
    config_t cfg;
    config_init(&cfg);
    if (config_read_file(&cfg, path.c_str()) != CONFIG_TRUE) {
        *err = config_error_type(&cfg) == CONFIG_ERR_FILE_IO
                   ? path + ": cannot read file"
                   : path + ":" + std::to_string(config_error_line(&cfg)) + ": " + config_error_text(&cfg);
        config_destroy(&cfg);
        return -1;
    }
    *out = Scenario();
    Reader r{path, err};
    char known_err[512];
    if (xb_cfg_check_known(&cfg, path.c_str(), kKnown, known_err, sizeof known_err)) {
        *err = known_err;  // names the file and line itself
        r.failed = true;
    }
    const config_setting_t *sc = config_lookup(&cfg, "scenario");
    const char *robot = nullptr, *field = nullptr;
    if (!sc || config_setting_lookup_string(sc, "robot_config", &robot) != CONFIG_TRUE ||
        config_setting_lookup_string(sc, "field_config", &field) != CONFIG_TRUE)
        r.fail("needs scenario.robot_config and scenario.field_config");
    char e[512];
    if (!r.failed) {
        out->robot_config = resolve(path, robot);
        out->field_config = resolve(path, field);
        if (xb_load_robot_params(out->robot_config.c_str(), &out->robot, e, sizeof e) ||
            xb_load_field_params(out->field_config.c_str(), &out->field, &out->camera, e, sizeof e))
            r.fail(e);
    }
    if (!r.failed) {
        read_robots(r, config_setting_get_member(sc, "robots"), out);
        read_options(r, sc, out);
    }
    config_destroy(&cfg);
    return r.failed ? -1 : 0;
}

std::unique_ptr<World> make_world(const Scenario &s)
{
    auto w = std::make_unique<World>(s.world, s.field);
    for (const ScenarioRobot &r : s.robots)
        w->add_robot(r.team, r.id, s.robot, r.drive, r.x, r.y, r.phi);
    w->ball().pos = s.ball_pos;
    w->ball().vel = w->ball().roll_vel = s.ball_vel;
    return w;
}

}  // namespace sim
