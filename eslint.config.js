// ESLint for the whole repository (flat config): the recommended JavaScript and typescript-eslint rules,
// React's rules of hooks in the editor, and nothing that Prettier already decides (layout is Prettier's).
import js from '@eslint/js';
import globals from 'globals';
import reactHooks from 'eslint-plugin-react-hooks';
import tseslint from 'typescript-eslint';

export default tseslint.config(
  {
    ignores: [
      '**/dist/**',
      '**/node_modules/**',
      '**/generated/**',
      'test-results/**',
      'playwright-report/**',
      'bench/out/**',
      'tmp/**',
      '.gl/**',
    ],
  },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: {
      // Code here runs in Node (CLI, scripts, tests), in browsers (editor, renderer) and in workers.
      globals: { ...globals.node, ...globals.browser, ...globals.worker },
    },
    rules: {
      // Unused names are mistakes, except the ones that say they are unused on purpose.
      '@typescript-eslint/no-unused-vars': [
        'error',
        { argsIgnorePattern: '^_', varsIgnorePattern: '^_', caughtErrors: 'none' },
      ],
    },
  },
  {
    files: ['apps/editor/src/**/*.{ts,tsx}'],
    plugins: { 'react-hooks': reactHooks },
    rules: {
      'react-hooks/rules-of-hooks': 'error',
      'react-hooks/exhaustive-deps': 'warn',
    },
  },
);
