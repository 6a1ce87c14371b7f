# bucketdem_render: headless OpenGL renderer (issue 5). Not yet written.
