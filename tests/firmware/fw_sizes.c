/* fw_sizes.c: one object of each core type, so that `nm -S` of this object
 * gives sizeof() as the target compiler lays it out (fw_report.py). */
#include "borenav/bn_checkpoint.h"
#include "borenav/bn_ekf.h"
#include "borenav/bn_mech.h"
#include "borenav/bn_nav.h"
#include "borenav/bn_survey.h"
#include "borenav/bn_zupt.h"

bn_nav fw_sizeof_bn_nav;
bn_mech fw_sizeof_bn_mech;
bn_ekf fw_sizeof_bn_ekf;
bn_zupt fw_sizeof_bn_zupt;
bn_survey_tool fw_sizeof_bn_survey_tool;
bn_survey_station fw_sizeof_bn_survey_station;
unsigned char fw_sizeof_checkpoint_block[BN_CHECKPOINT_SIZE];
