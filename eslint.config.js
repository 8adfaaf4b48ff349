import js from '@eslint/js';
import globals from 'globals';

export default [
  {
    ignores: [
      'node_modules/',
      'dist/',
      'sample/',
      'public/datasets/',
      'test/output/',
      '.bench/',
      'scratch/',
      'python/.venv/',
    ],
  },
  js.configs.recommended,
  {
    languageOptions: { ecmaVersion: 2024, sourceType: 'module', globals: { ...globals.node } },
    rules: { 'no-unused-vars': ['error', { argsIgnorePattern: '^_' }] },
  },
  {
    // browser code, and browser tests (their page.evaluate callbacks run in the page)
    files: ['src/**/*.js', 'nodes/**/*.js', 'test/browser/**/*.js', 'tools/bench/renderPage.js'],
    languageOptions: { globals: { ...globals.browser, defineClass: 'readonly' } },
  },
];
