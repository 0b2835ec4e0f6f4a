/* A ROS 2 node's view of phri, built on Cyclone DDS instead of Fast DDS: reads joint_states, scan,
 * odom_pose and force/compensated as their ROS 2 types and publishes cmd_vel (forward at
 * SPEED m/s at 50 Hz with QoS the table accepts: best effort, 30 ms deadline and 50 ms automatic lease
 * offered, under its 40 and 60 ms). Prints one JSON line: per topic the samples taken and a field of the first and last,
 * and how far odom_pose moved while it commanded.
 *   cyclone_peer DOMAIN SECONDS SPEED_M_S */
#include "dds/dds.h"
#include "ros2_types.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static dds_entity_t reader(dds_entity_t pp, const dds_topic_descriptor_t* desc, const char* name) {
  dds_entity_t t = dds_create_topic(pp, desc, name, NULL, NULL);
  if (t < 0) { fprintf(stderr, "cyclone_peer: topic %s: %s\n", name, dds_strretcode(-t)); exit(1); }
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  dds_entity_t r = dds_create_reader(pp, t, q, NULL);
  dds_delete_qos(q);
  if (r < 0) { fprintf(stderr, "cyclone_peer: reader %s: %s\n", name, dds_strretcode(-r)); exit(1); }
  return r;
}

/* Takes what arrived; returns the count; *first / *last get f(sample) of the first ever and the newest. */
typedef double (*field_fn)(const void*);
static long take_all(dds_entity_t r, field_fn f, long* count, double* first, double* last) {
  void* buf[16] = {NULL};
  dds_sample_info_t info[16];
  long got = 0;
  int n;
  while ((n = dds_take(r, buf, info, 16, 16)) > 0) {
    for (int i = 0; i < n; ++i) {
      if (!info[i].valid_data) continue;
      const double v = f(buf[i]);
      if (*count == 0) *first = v;
      *last = v;
      ++*count, ++got;
    }
    dds_return_loan(r, buf, n);
  }
  return got;
}

static double js_q1(const void* s) {
  const sensor_msgs_msg_dds__JointState_* m = s;
  return m->position._length > 0 ? m->position._buffer[0] : NAN;
}
static double scan_n(const void* s) { return (double)((const sensor_msgs_msg_dds__LaserScan_*)s)->ranges._length; }
static double odom_x(const void* s) { return ((const geometry_msgs_msg_dds__PoseStamped_*)s)->pose.position.x; }
static double wrench_fz(const void* s) { return ((const geometry_msgs_msg_dds__WrenchStamped_*)s)->wrench.force.z; }

int main(int argc, char** argv) {
  if (argc != 4) { fprintf(stderr, "usage: cyclone_peer DOMAIN SECONDS SPEED_M_S\n"); return 2; }
  const int domain = atoi(argv[1]);
  const double seconds = atof(argv[2]), speed = atof(argv[3]);
  dds_entity_t pp = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  if (pp < 0) { fprintf(stderr, "cyclone_peer: participant: %s\n", dds_strretcode(-pp)); return 1; }
  dds_entity_t js = reader(pp, &sensor_msgs_msg_dds__JointState__desc, "rt/joint_states");
  dds_entity_t scan = reader(pp, &sensor_msgs_msg_dds__LaserScan__desc, "rt/scan");
  dds_entity_t odom = reader(pp, &geometry_msgs_msg_dds__PoseStamped__desc, "rt/odom_pose");
  dds_entity_t wrench = reader(pp, &geometry_msgs_msg_dds__WrenchStamped__desc, "rt/force/compensated");
  dds_entity_t raw = reader(pp, &geometry_msgs_msg_dds__WrenchStamped__desc, "rt/force/raw");
  dds_entity_t ct = dds_create_topic(pp, &geometry_msgs_msg_dds__Twist__desc, "rt/cmd_vel", NULL, NULL);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_deadline(q, DDS_MSECS(30));  /* under the 40 ms requested: RTPS time rounding must not make it more */
  dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, DDS_MSECS(50));  /* the same, against 60 ms */
  dds_entity_t cmd = dds_create_writer(pp, ct, q, NULL);
  dds_delete_qos(q);
  if (cmd < 0) { fprintf(stderr, "cyclone_peer: writer cmd_vel: %s\n", dds_strretcode(-cmd)); return 1; }

  long n_js = 0, n_scan = 0, n_odom = 0, n_wrench = 0, n_raw = 0, sent = 0;
  double q1_first = NAN, q1_last = NAN, scan_first = NAN, scan_last = NAN;
  double x_first = NAN, x_last = NAN, fz_first = NAN, fz_last = NAN, raw_first = NAN, raw_last = NAN;
  double x_at_first_cmd = NAN;
  const double start = now_s();
  double next = start;
  geometry_msgs_msg_dds__Twist_ tw = {{0, 0, 0}, {0, 0, 0}};
  while (now_s() - start < seconds) {
    take_all(js, js_q1, &n_js, &q1_first, &q1_last);
    take_all(scan, scan_n, &n_scan, &scan_first, &scan_last);
    take_all(odom, odom_x, &n_odom, &x_first, &x_last);
    take_all(wrench, wrench_fz, &n_wrench, &fz_first, &fz_last);
    take_all(raw, wrench_fz, &n_raw, &raw_first, &raw_last);
    /* Command once the simulator is heard (its odometry), as a base controller would. */
    if (n_odom > 0 && now_s() >= next) {
      if (sent == 0) x_at_first_cmd = x_last;
      tw.linear.x = speed;
      if (dds_write(cmd, &tw) == DDS_RETCODE_OK) ++sent;
      next += 0.02;
    }
    dds_sleepfor(DDS_MSECS(2));
  }
  tw.linear.x = 0;
  for (int i = 0; i < 5; ++i) dds_write(cmd, &tw), dds_sleepfor(DDS_MSECS(20));
  printf("{\"joint_states\": {\"samples\": %ld, \"q1_first\": %.6f, \"q1_last\": %.6f}, "
         "\"scan\": {\"samples\": %ld, \"ranges\": %.0f}, "
         "\"odom_pose\": {\"samples\": %ld, \"x_first\": %.6f, \"x_at_first_command\": %.6f, \"x_last\": %.6f}, "
         "\"force_compensated\": {\"samples\": %ld, \"fz_last\": %.4f}, \"force_raw\": {\"samples\": %ld}, "
         "\"cmd_vel\": {\"sent\": %ld, \"speed_m_s\": %.3f}}\n",
         n_js, q1_first, q1_last, n_scan, scan_last, n_odom, x_first, x_at_first_cmd, x_last, n_wrench, fz_last, n_raw,
         sent, speed);
  dds_delete(pp);
  return 0;
}
