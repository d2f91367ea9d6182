/**
 * Test support shared by every test package: the command-line harness ({@link org.areaprotection.testing.Cli}),
 * the one way to draw a small map and instance as ASCII ({@link org.areaprotection.testing.Drawing}), the one
 * way to find a file of the repository ({@link org.areaprotection.testing.RepoFiles}), and the tag of the
 * slow tests ({@link org.areaprotection.testing.Slow}).
 */
package org.areaprotection.testing;
