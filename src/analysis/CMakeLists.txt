# bucketdem_analysis: measured data, compare, diagnose (issue 4). Not yet written.
